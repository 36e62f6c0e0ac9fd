#pragma once
// One reading of the glove: five raw sensor values, thumb to little, as 12-bit
// counts (0..4095), with the time it was taken. Sources with other resolutions
// (an 8-bit serial glove, a 16-bit ADC) scale to 12 bits before they hand a
// frame on, so the calibration (eq. 4) always sees the same range.
#include <array>
#include <cstdint>

#include "glovebridge/core/capacity.hpp"

namespace glovebridge::hal {

// The hand's vocabulary is the core's (core/capacity.hpp).
inline constexpr int kFingers = core::kFingers;
inline constexpr std::uint16_t kMaxCount = core::kMaxCount;

struct RawFrame {
  std::uint64_t t_us = 0;                        // monotonic time of the reading
  std::array<std::uint16_t, kFingers> counts{};  // thumb, index, middle, ring, little
};

}  // namespace glovebridge::hal
