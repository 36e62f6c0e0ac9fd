#pragma once
// Integer square root and helpers, written out so that no float hides in the core.
#include <bit>
#include <cstdint>

namespace glovebridge::core {

// Number of significant bits: bit_length(0) = 0, bit_length(1) = 1, bit_length(255) = 8.
constexpr int bit_length(std::uint64_t v) { return static_cast<int>(std::bit_width(v)); }

// floor(sqrt(v)) for any 64-bit v. Newton's iteration from an initial guess
// above the root (2^ceil(bits/2)) decreases monotonically onto the floor root,
// in about six steps for 64-bit inputs.
constexpr std::uint32_t isqrt64(std::uint64_t v) {
  if (v < 2) return static_cast<std::uint32_t>(v);
  std::uint64_t x = std::uint64_t{1} << ((bit_length(v) + 1) / 2);
  for (;;) {
    const std::uint64_t y = (x + v / x) >> 1;
    if (y >= x) break;
    x = y;
  }
  return static_cast<std::uint32_t>(x);
}

}  // namespace glovebridge::core
