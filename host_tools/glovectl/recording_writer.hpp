#pragma once
// What glovectl record writes: the shared joint CSV format
// (../shared/data/README.md: t, the 15 joints in degrees, trial, motion) and
// BVH motion (a hand skeleton whose 15 joints each turn about their own X
// axis by the joint's angle; frame time = 1 / the glove's rate).
#include <array>
#include <string>
#include <vector>

#include "glovebridge/hal/pose.hpp"

namespace glovebridge::glovectl {

struct RecordedFrame {
  double t = 0;  // seconds from the first frame
  std::array<float, hal::kJoints> angle_deg{};
};

std::string joint_csv_text(const std::vector<RecordedFrame>& frames, const std::string& motion);
std::string bvh_text(const std::vector<RecordedFrame>& frames, double rate_hz);

}  // namespace glovebridge::glovectl
