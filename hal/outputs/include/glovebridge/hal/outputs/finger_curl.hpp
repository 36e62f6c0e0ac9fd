#pragma once
// A curl (hal/pose_curl.hpp: joint_curl, finger_curl, found here unqualified
// from the enclosing namespace) as the wire's integer: the joystick axes, the
// OpenGloves values. Inline: about 90 calls a frame (docs/PERFORMANCE.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "glovebridge/hal/outputs/wire_units.hpp"
#include "glovebridge/hal/pose.hpp"
#include "glovebridge/hal/pose_curl.hpp"
#include "glovebridge/hal/raw_frame.hpp"

namespace glovebridge::hal::outputs {

// A curl in [0, 1] as an integer on 0..max (OpenGloves and the joystick use 4095).
inline std::uint16_t curl_to_int(float curl, std::uint16_t max = kMaxCount) {
  if (std::isnan(curl)) return 0;
  // x in 0..65535, rounded as std::lround does, without libm's call.
  const float x = std::clamp(curl, 0.0f, 1.0f) * static_cast<float>(max);
  return static_cast<std::uint16_t>(wire::round_half_away(x));
}

}  // namespace glovebridge::hal::outputs
