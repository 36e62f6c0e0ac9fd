#pragma once
#include <array>
#include <cstdint>

#include "glovebridge/core/capacity.hpp"
#include "glovebridge/core/fixed.hpp"

namespace glovebridge::core {

// Bits of Output::flags.
enum OutputFlags : std::uint8_t {
  kFlagInputClamped = 1u << 0,  // a count above 4095 or an S beyond the sensor limit
  kFlagRangeClamped = 1u << 1,  // a cubic was held at the edge of its fitted range
  kFlagAngleSaturated = 1u << 2,
};

struct Output {
  std::array<Q16, kJoints> angle{};      // degrees, flat CSV joint order
  std::array<Q16, kMaxMotions> ratio{};  // sum to exactly 1.0 over motion_count
  std::uint8_t motion_count = 0;
  std::array<Q16, kFingers> s{};                      // eq. 4 output, degrees
  std::array<std::uint32_t, kMaxMotions> distance{};  // l_p, Q16 degrees
  std::uint8_t flags = 0;
};

}  // namespace glovebridge::core
