#pragma once
// `sink web` (or --view web): the poses go to the browser page served by
// WebServer. publish() formats one frame and hands it over; it never waits for
// a browser (see web_server.hpp for the hand-off and the per-client drops).
//
//   sink web listen=127.0.0.1:8075 assets=DIR queue=256 clients=8 token=SECRET recordings=DIR
#include <memory>
#include <string>
#include <vector>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/outputs/web_server.hpp"
#include "glovebridge/hal/pose_sink.hpp"

namespace glovebridge::hal::outputs {

class WebSink final : public hal::PoseSink {
 public:
  WebSink(WebServerOptions opt, const std::vector<std::string>& motion_names,
          const std::string& title);
  void publish(const hal::Pose& pose) override;
  // sent: frames handed to the server; dropped: frames slow viewers skipped.
  hal::SinkStats stats() const override;
  std::string describe() const override { return "web view on " + server_.url(); }
  const WebServer& server() const { return server_; }
  std::string view_url() const override { return server_.url(); }

 private:
  std::string assets_dir_;  // said at start: which page a viewer gets
  WebServer server_;
  std::uint64_t published_ = 0;
};

// Options of a board's `sink web` line; keys are checked (FILE:LINE on error).
WebServerOptions web_options(const hal::BoardEntry& entry);

// The recordings the page serves when no `recordings=` is set: under systemd
// $STATE_DIRECTORY/recordings (/var/lib/glovebridge/recordings), else none.
std::string default_recordings_dir();

}  // namespace glovebridge::hal::outputs
