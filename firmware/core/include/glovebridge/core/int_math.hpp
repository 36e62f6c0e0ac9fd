#pragma once
// Integer square roots and helpers, written out so that no float hides in the core.
#include <bit>
#include <cstdint>

namespace glovebridge::core {

// Number of significant bits: bit_length(0) = 0, bit_length(1) = 1, bit_length(255) = 8.
constexpr int bit_length(std::uint64_t v) { return static_cast<int>(std::bit_width(v)); }

// floor(sqrt(v)) by Newton's iteration from any start x0 >= floor(sqrt(v)).
// From such a start the integer step floor((x + v / x) / 2) never goes below
// the floor root (AM-GM) and strictly decreases while above it, so the first
// step that does not decrease ends on the root. A start close above the root
// saves steps.
constexpr std::uint32_t isqrt64_from(std::uint64_t v, std::uint64_t x0) {
  if (v < 2) return static_cast<std::uint32_t>(v);
  std::uint64_t x = x0;
  for (;;) {
    const std::uint64_t y = (x + v / x) >> 1;
    if (y >= x) break;
    x = y;
  }
  return static_cast<std::uint32_t>(x);
}

// The power of two 2^ceil(bits/2): above sqrt(v), and at most twice it.
constexpr std::uint64_t sqrt_start(std::uint64_t v) {
  return std::uint64_t{1} << ((bit_length(v) + 1) / 2);
}

// floor(sqrt(v)) for any 64-bit v, in about six steps for 64-bit inputs.
constexpr std::uint32_t isqrt64(std::uint64_t v) { return isqrt64_from(v, sqrt_start(v)); }

// An integer strictly above sqrt(v), and at most floor(sqrt(v)) + 2, for any
// 32-bit v: four Newton steps from sqrt_start, without the test for the end.
// Each step stays >= floor(sqrt(v)) (as above); the ratio to the root goes
// from at most 2 to 1.25, 1.025, 1.0003 and 1 + 5e-8, which is less than 0.01
// above the root for every 32-bit v. For thresholds, where being above is what
// counts and the exact root would cost a loop with a test per step.
constexpr std::uint32_t sqrt_above32(std::uint32_t v) {
  if (v == 0) return 1;
  std::uint32_t x = static_cast<std::uint32_t>(sqrt_start(v));
  for (int i = 0; i < 4; ++i) x = (x + v / x) >> 1;
  return x + 1;
}

}  // namespace glovebridge::core
