#pragma once
// One reading of the glove: five raw sensor values, thumb to little, as 12-bit
// counts (0..4095), with the time it was taken. Sources with other resolutions
// (an 8-bit serial glove, a 16-bit ADC) scale to 12 bits before they hand a
// frame on, so the calibration (eq. 4) always sees the same range.
#include <array>
#include <cstdint>

namespace glovebridge::hal {

inline constexpr int kFingers = 5;
inline constexpr std::uint16_t kMaxCount = 4095;

struct RawFrame {
  std::uint64_t t_us = 0;                        // monotonic time of the reading
  std::array<std::uint16_t, kFingers> counts{};  // thumb, index, middle, ring, little
};

}  // namespace glovebridge::hal
