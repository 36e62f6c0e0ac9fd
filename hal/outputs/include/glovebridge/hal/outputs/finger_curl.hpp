#pragma once
// Curl: how far a joint or a finger is bent, 0 (straight) to 1 (fully flexed).
// Joystick axes (HID report 2), the CAN finger frames and the OpenGloves line all
// carry curl rather than degrees, so they share this one mapping (docs/OPENGLOVES.md
// gives the table and the reasoning). Inline: every sink calls them for every
// joint of every pose (about 90 calls a frame, docs/PERFORMANCE.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "glovebridge/hal/outputs/wire_units.hpp"
#include "glovebridge/hal/pose.hpp"
#include "glovebridge/hal/raw_frame.hpp"

namespace glovebridge::hal::outputs {

// Curl of one joint (index 0..14): the pose's joint_curl (from the user's open
// hand, core/gestures.hpp), clamped to [0, 1]; NaN counts as 0.
inline float joint_curl(const Pose& pose, int joint) {
  const float c = pose.joint_curl[static_cast<std::size_t>(joint)];
  if (std::isnan(c)) return 0.0f;
  return std::clamp(c, 0.0f, 1.0f);
}

// Curl of a finger (0 thumb .. 4 little): the mean of its three joint curls.
inline float finger_curl(const Pose& pose, int finger) {
  float sum = 0.0f;
  for (int j = 0; j < 3; ++j) sum += joint_curl(pose, finger * 3 + j);
  return sum / 3.0f;
}

// A curl in [0, 1] as an integer on 0..max (OpenGloves and the joystick use 4095).
inline std::uint16_t curl_to_int(float curl, std::uint16_t max = kMaxCount) {
  if (std::isnan(curl)) return 0;
  // x in 0..65535, rounded as std::lround does, without libm's call.
  const float x = std::clamp(curl, 0.0f, 1.0f) * static_cast<float>(max);
  return static_cast<std::uint16_t>(wire::round_half_away(x));
}

}  // namespace glovebridge::hal::outputs
