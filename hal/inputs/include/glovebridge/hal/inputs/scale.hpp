#pragma once
// Every source hands on 12-bit counts (raw_frame.hpp). These helpers map a reading of
// another resolution onto 0..4095 so that full scale stays full scale (an 8-bit 255
// becomes 4095, not 4080), rounding to nearest.
#include <algorithm>
#include <cstdint>

#include "glovebridge/hal/raw_frame.hpp"

namespace glovebridge::hal::inputs {

// `value` is a reading of a `bits`-bit converter (1..31); negative readings (a
// differential ADC below zero) clamp to 0, readings above full scale to 4095.
constexpr std::uint16_t scale_to_12bit(std::int64_t value, int bits) {
  const std::int64_t full = (std::int64_t{1} << bits) - 1;
  value = std::clamp<std::int64_t>(value, 0, full);
  if (bits == 12) return static_cast<std::uint16_t>(value);
  return static_cast<std::uint16_t>((value * kMaxCount + full / 2) / full);
}

}  // namespace glovebridge::hal::inputs
