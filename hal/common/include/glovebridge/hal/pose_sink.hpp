#pragma once
// A pose sink takes the newest pose. publish() never blocks: a sink that cannot
// send now keeps only the newest pose for later and counts what it replaced.
#include <cstdint>
#include <string>

#include "glovebridge/hal/pose.hpp"

namespace glovebridge::hal {

struct SinkStats {
  std::uint64_t sent = 0;     // poses written out
  std::uint64_t dropped = 0;  // poses replaced by a newer one before they could go
  std::uint64_t errors = 0;   // write errors other than "busy"
};

class PoseSink {
 public:
  virtual ~PoseSink() = default;
  virtual void publish(const Pose& pose) = 0;
  // Called regularly even without new poses, to retry pending work (reconnects).
  virtual void poll() {}
  virtual SinkStats stats() const = 0;
  virtual std::string describe() const = 0;
  // True once the sink's output is gone for good (stdout's reader exited:
  // EPIPE; its terminal closed: EIO). The bridge stops when every sink is.
  virtual bool closed() const { return false; }
  // Views: where a person can watch this one (the web view's address; empty:
  // nowhere else), and a view that shows the others' addresses (the live
  // view's header) is told them.
  virtual std::string view_url() const { return {}; }
  virtual void show_view_url(const std::string& url) { (void)url; }
};

}  // namespace glovebridge::hal
