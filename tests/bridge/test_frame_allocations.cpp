// The bridge's whole frame allocates nothing in its steady state: every global
// operator new of this test binary is counted (tests/support/counting_new) while 100,000 frames go
// through the pipeline with every sink a board can have (frame_rig.hpp: JSON lines, HID, CAN log,
// OpenGloves on a PTY), and the count must not move. Whatever the sweep happens to
// reach (the paced OpenGloves sink encodes the poses the clock lets through), every
// sink is also handed, between frames, the poses that make its longest output, and
// the driver's side of the PTY sends "Z" and force-feedback lines.
#include <gtest/gtest.h>

#include <cfloat>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "counting_new.hpp"
#include "frame_rig.hpp"

namespace glovebridge::bridge {

namespace {

using testing::FrameRig;

class TempDir {
 public:
  TempDir() {
    std::string t = (std::filesystem::temp_directory_path() / "glovebridge-frame-XXXXXX").string();
    if (!::mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
    path_ = t;
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

TEST(FrameAllocations, CounterSeesAnAllocation) {
  const long before = glovebridge::testing::allocations_so_far();
  glovebridge::testing::allocate_a_probe();
  EXPECT_EQ(glovebridge::testing::allocations_so_far() - before, 1);
}

// The poses that give each sink its longest output, for both hands: every key
// present (every button on, all eight ratios, every finger "between", the 5DT
// number at its most digits) and every number at its widest: curls of FLT_MAX
// (OpenGloves and the joystick clamp them to 4095 everywhere) and of -FLT_MAX
// (JSON writes all 39 digits and the sign), angles and ratios likewise, the
// sequence number and time at their largest.
std::vector<glovebridge::hal::Pose> widest_poses() {
  std::vector<glovebridge::hal::Pose> out;
  for (const auto hand : {glovebridge::core::Hand::left, glovebridge::core::Hand::right}) {
    for (const float v : {FLT_MAX, -FLT_MAX}) {
      glovebridge::hal::Pose p;
      p.seq = UINT32_MAX;
      p.t_us = UINT64_MAX;
      p.angle_deg.fill(v);
      p.ratio.fill(v);
      p.motion_count = UINT8_MAX;
      p.status = UINT8_MAX;
      p.joint_curl.fill(v);
      p.fingers_open = 0;
      p.fingers_closed = 0;
      p.gesture = INT8_MIN;
      p.buttons = glovebridge::hal::kButtonGrab | glovebridge::hal::kButtonPinch |
                  glovebridge::hal::kButtonTrigger;
      p.hand = hand;
      out.push_back(p);
    }
  }
  return out;
}

// Counted from the first frame after the rig is built: every sink sizes its
// buffers when it is made, for the longest output its format allows, so there is
// no warm-up for a buffer to "reach its size" in (with one, whether the sweep
// had shown a sink its longest line yet depended on the clock: issue 30).
TEST(FrameAllocations, SteadyStateFramesThroughEverySinkAllocateNothing) {
  TempDir dir;
  FrameRig rig(dir.path());
  const auto& sinks = rig.pipeline().sinks();
  ASSERT_EQ(sinks.size(), 4u);
  const std::vector<glovebridge::hal::Pose> widest = widest_poses();

  constexpr int kFrames = 100'000;
  constexpr int kWidestEvery = 1000;  // frames between two rounds of the widest poses
  std::uint64_t extra = 0;            // poses handed to each sink beside the pipeline's
  int unsent_requests = 0;
  const long before = glovebridge::testing::allocations_so_far();
  for (int i = 0; i < kFrames; ++i) {
    if (i % kWidestEvery == 0) {
      for (const auto& p : widest) {
        for (const auto& s : sinks) s->publish(p);
        ++extra;
      }
      // The driver asks for the info reply and sends force feedback (alpha encoding).
      if (!rig.driver_says("Z\n")) ++unsent_requests;
      if (!rig.driver_says("A1000B2000C3000D4000E4095\n")) ++unsent_requests;
    }
    rig.turn();
  }
  const long allocations = glovebridge::testing::allocations_so_far() - before;

  EXPECT_EQ(allocations, 0) << "heap allocations in " << kFrames << " frames";
  // Every frame really went out: JSON, HID and the CAN log write each one;
  // the OpenGloves PTY sends or replaces (dropped) each, and its reader got lines.
  EXPECT_EQ(rig.pipeline().stats().poses, std::uint64_t{kFrames});
  for (std::size_t k = 0; k < sinks.size(); ++k) {
    const auto st = sinks[k]->stats();
    EXPECT_EQ(st.errors, 0u) << sinks[k]->describe();
    if (k < 3)
      EXPECT_EQ(st.sent, kFrames + extra) << sinks[k]->describe();
    else
      EXPECT_GT(st.sent, 0u) << sinks[k]->describe();
  }
  EXPECT_GT(rig.pty_bytes(), 0u);
  EXPECT_EQ(unsent_requests, 0);
  // The requests reached the sink inside the measured frames (the last few may
  // still be in the PTY: only some are required).
  EXPECT_GT(rig.opengloves().counters().info_requests, 0u);
  EXPECT_GT(rig.opengloves().counters().ignored_lines, 0u);
}

}  // namespace

}  // namespace glovebridge::bridge
