#pragma once
// Signed 32-bit fixed point with the number of fraction bits in the type
// (Fixed<16> is Q15.16). Products go through a 64-bit intermediate, results are
// rounded to nearest and saturated to the 32-bit range: nothing wraps. The step
// never touches floating point; to_double and from_double below are the one
// boundary for the layers above (compile.hpp for the model, the gestures of a
// pose).
#include <cstdint>

namespace glovebridge::core {

inline constexpr std::int32_t kRawMax = INT32_MAX;
inline constexpr std::int32_t kRawMin = INT32_MIN;

constexpr std::int32_t saturate32(std::int64_t v) {
  return v > kRawMax ? kRawMax : (v < kRawMin ? kRawMin : static_cast<std::int32_t>(v));
}

// v / 2^shift rounded to nearest, ties toward +infinity; shift in 1..62.
// Branch-free: C++20 defines >> of a negative value as an arithmetic shift.
// |v| must stay below 2^63 - 2^(shift-1), which every caller's range ensures.
constexpr std::int64_t round_shift(std::int64_t v, int shift) {
  return (v + (std::int64_t{1} << (shift - 1))) >> shift;
}

template <int F>
struct Fixed {
  static_assert(F >= 0 && F <= 30, "fraction bits 0..30");
  static constexpr int kFrac = F;
  std::int32_t raw = 0;

  static constexpr Fixed from_raw(std::int32_t r) { return Fixed{r}; }
  static constexpr Fixed from_int(std::int32_t i) {
    return Fixed{saturate32(static_cast<std::int64_t>(i) * (std::int64_t{1} << F))};
  }
  friend constexpr bool operator==(Fixed, Fixed) = default;
  friend constexpr auto operator<=>(Fixed a, Fixed b) { return a.raw <=> b.raw; }
};

// The value as a double, for the layers above the core (the step never uses
// it): exact, a 32-bit raw value fits a double's 53-bit mantissa. The one
// spelling of `raw / 65536.0` for Q16.
template <int F>
constexpr double to_double(Fixed<F> v) {
  return v.raw / static_cast<double>(std::int64_t{1} << F);
}

// The nearest Fixed<F> to v (halves away from zero, as std::round), into
// `out`; false, and `out` untouched, when v is not a number or lies outside the
// format (v * 2^F beyond the 32-bit range). The one spelling of
// `lround(v * 65536.0)` for every layer: a caller refuses or decides, it never
// clips silently. No <cmath>: the core's headers stay freestanding.
template <int F>
constexpr bool from_double(double v, Fixed<F>& out) {
  const double scaled = v * static_cast<double>(std::int64_t{1} << F);  // exact: a power of 2
  // NaN fails both comparisons; the bounds are the halves that still round in.
  if (!(scaled > -2147483648.5 && scaled < 2147483647.5)) return false;
  std::int64_t r = static_cast<std::int64_t>(scaled);  // toward zero; exact below 2^52
  const double rest = scaled - static_cast<double>(r);
  if (rest >= 0.5) ++r;
  if (rest <= -0.5) --r;
  if (r > kRawMax || r < kRawMin) return false;
  out = Fixed<F>::from_raw(static_cast<std::int32_t>(r));
  return true;
}

template <int F>
constexpr Fixed<F> sat_add(Fixed<F> a, Fixed<F> b) {
  return Fixed<F>::from_raw(saturate32(std::int64_t{a.raw} + b.raw));
}

template <int F>
constexpr Fixed<F> sat_sub(Fixed<F> a, Fixed<F> b) {
  return Fixed<F>::from_raw(saturate32(std::int64_t{a.raw} - b.raw));
}

// Rescale between formats, rounding and saturating.
template <int R, int F>
constexpr Fixed<R> convert(Fixed<F> v) {
  if constexpr (R >= F) {
    return Fixed<R>::from_raw(saturate32(std::int64_t{v.raw} * (std::int64_t{1} << (R - F))));
  } else {
    return Fixed<R>::from_raw(saturate32(round_shift(v.raw, F - R)));
  }
}

// a * b in the result format R (A + B - R must be >= 1: a real narrowing).
template <int R, int A, int B>
constexpr Fixed<R> mul(Fixed<A> a, Fixed<B> b) {
  static_assert(A + B - R >= 1 && A + B - R <= 62, "mul needs a narrowing shift");
  return Fixed<R>::from_raw(saturate32(round_shift(std::int64_t{a.raw} * b.raw, A + B - R)));
}

template <int F>
constexpr Fixed<F> clamp(Fixed<F> v, Fixed<F> lo, Fixed<F> hi) {
  return v < lo ? lo : (hi < v ? hi : v);
}

// The formats used by the estimator (docs/FIXED_POINT.md lists every quantity).
using Q16 = Fixed<16>;  // degrees, ratios: range +-32768, step 1.5e-5
using Q24 = Fixed<24>;  // calibration gain (degrees per count): range +-128, step 6e-8
using Q12 = Fixed<12>;  // cubic coefficients: range +-524288 degrees, step 2.4e-4

}  // namespace glovebridge::core
