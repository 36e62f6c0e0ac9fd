#pragma once
// The compact live view for a terminal: a bar per joint, grouped by finger,
// and the motion mix. Redrawn in place at most ~20 times a second; poses in
// between are counted as dropped (the view is for eyes, not for data).
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "glovebridge/hal/pose_sink.hpp"

namespace glovebridge::bridge {

class LiveView final : public hal::PoseSink {
 public:
  LiveView(std::FILE* out, std::vector<std::string> motion_names, std::string title);
  ~LiveView() override;
  void publish(const hal::Pose& pose) override;
  hal::SinkStats stats() const override { return stats_; }
  bool closed() const override { return closed_; }
  std::string describe() const override { return "live view on the terminal"; }

 private:
  std::FILE* out_;
  std::vector<std::string> motions_;
  std::string title_;
  std::uint64_t last_draw_us_ = 0;
  bool drawn_ = false;
  hal::SinkStats stats_;
  bool closed_ = false;
};

// One frame of the view as text (tests check it; the sink adds cursor moves).
std::string render_live_view(const hal::Pose& pose, const std::vector<std::string>& motions,
                             const std::string& title);

}  // namespace glovebridge::bridge
