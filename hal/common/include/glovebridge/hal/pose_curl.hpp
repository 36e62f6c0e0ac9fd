#pragma once
// Curl: how far a joint or a finger is bent, 0 (straight) to 1 (fully flexed).
// The joystick axes (HID report 2), the CAN finger frames, the OpenGloves line
// and the bridge's JSON line all carry it, through these two (docs/OPENGLOVES.md
// gives the table and the reasoning; hal/outputs/finger_curl.hpp turns a curl
// into the wire's integers). Inline: every sink calls them for every joint of
// every pose (about 90 calls a frame, docs/PERFORMANCE.md).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "glovebridge/hal/pose.hpp"

namespace glovebridge::hal {

// Curl of one joint (index 0..14): the pose's joint_curl (from the user's open
// hand, core/gestures.hpp), clamped to [0, 1]; NaN counts as 0.
inline float joint_curl(const Pose& pose, int joint) {
  const float c = pose.joint_curl[static_cast<std::size_t>(joint)];
  if (std::isnan(c)) return 0.0f;
  return std::clamp(c, 0.0f, 1.0f);
}

// Curl of a finger (0 thumb .. 4 little): the mean of its three joint curls,
// in T. The wire sinks take float (their integers come from it); the JSON line
// prints 4 decimals of the double mean, which for 16 of the 196,609 sums the
// core can produce rounds otherwise than the float one (test_pose_curl.cpp).
template <class T = float>
inline T finger_curl(const Pose& pose, int finger) {
  T sum = 0;
  for (int j = 0; j < 3; ++j) sum += static_cast<T>(joint_curl(pose, finger * 3 + j));
  return sum / T{3};
}

}  // namespace glovebridge::hal
