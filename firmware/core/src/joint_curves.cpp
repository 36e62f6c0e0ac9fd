#include "glovebridge/core/joint_curves.hpp"

namespace glovebridge::core {
namespace {

// Coefficients are Q12; x = S/256 is Q24 and its raw bits are S's Q16 raw bits,
// |x| <= 2. With |a[k]| < 2^31 the accumulator stays below 15 * 2^31 < 2^35, so
// acc * x < 2^60 never overflows and one saturation at the end suffices.
std::int32_t horner_q12(const std::array<std::int32_t, 4>& a, std::int32_t x_q24) {
  std::int64_t acc = a[3];
  for (int k = 2; k >= 0; --k) acc = round_shift(acc * x_q24, 24) + a[k];
  return saturate32(acc);
}

Q16 q12_to_q16(std::int32_t v) { return Q16::from_raw(saturate32(std::int64_t{v} * 16)); }

std::array<std::int32_t, 4> raw4(const std::array<Q12, 4>& a) {
  return {a[0].raw, a[1].raw, a[2].raw, a[3].raw};
}

}  // namespace

Q16 eval_cubic(const std::array<Q12, 4>& a, Q16 s) {
  return q12_to_q16(horner_q12(raw4(a), s.raw));
}

void blend_coefficients(const Model& model, const Ratios& r, const Sensors& s, Angles& out) {
  // Eq. 8: ratio Q16 * coefficient Q12 summed in 64 bits (each product below
  // 2^17 * 2^31 = 2^48, a sum of 16 below 2^52), back to Q12. The ratios are
  // >= 0 and sum to 1, so each mix lies between the motions' coefficients and
  // fits 32 bits without a saturation. Motion by motion, so that a motion with
  // ratio 0 (another one hit exactly) costs nothing and the ten cubics' sums
  // are one straight run per motion; integer sums in any order are the same.
  std::array<std::array<std::int64_t, 4>, kFingers * kCubicSlots> sum{};
  for (int p = 0; p < model.motion_count; ++p) {
    const std::int64_t ratio = r[p].raw;
    if (ratio == 0) continue;
    const auto& cubic = model.motion[p].cubic;
    for (int f = 0; f < kFingers; ++f)
      for (int j = 0; j < kCubicSlots; ++j)
        for (int k = 0; k < 4; ++k) sum[f * kCubicSlots + j][k] += ratio * cubic[f][j].a[k].raw;
  }
  for (int f = 0; f < kFingers; ++f) {
    for (int j = 0; j < kCubicSlots; ++j) {
      const auto& c = sum[f * kCubicSlots + j];
      // Horner as horner_q12 does, on the mixed coefficients (each within
      // int32), saturated once to Q16: the Q12 result times 16 saturates the
      // same way as saturating in Q12 first and then in Q16.
      const std::int64_t x = s[f].raw;
      std::int64_t acc = round_shift(c[3], 16);
      for (int k = 2; k >= 0; --k) acc = round_shift(acc * x, 24) + round_shift(c[k], 16);
      out[f * kSlots + j] = Q16::from_raw(saturate32(acc * 16));
    }
  }
}

bool blend_angles(const Model& model, const Ratios& r, const Sensors& s, Angles& out) {
  const int n = model.motion_count;
  bool clamped = false;
  for (int f = 0; f < kFingers; ++f) {
    for (int j = 0; j < kCubicSlots; ++j) {
      std::int64_t sum = 0;  // ratio Q16 * angle Q12: Q28
      for (int p = 0; p < n; ++p) {
        if (r[p].raw == 0) continue;
        const Cubic& c = model.motion[p].cubic[f][j];
        Q16 x = s[f];
        if (model.clamp_cubics) {
          const Q16 held = clamp(x, c.s_min, c.s_max);
          clamped |= held != x;
          x = held;
        }
        sum += std::int64_t{r[p].raw} * horner_q12(raw4(c.a), x.raw);
      }
      out[f * kSlots + j] = q12_to_q16(saturate32(round_shift(sum, 16)));
    }
  }
  return clamped;
}

void couple_distal(const Model& model, Angles& out) {
  for (int f = 0; f < kFingers; ++f) {
    const Q16 mid = out[f * kSlots + 1];
    out[f * kSlots + 2] = sat_add(mul<16>(model.dip_ratio[f], mid), model.dip_offset[f]);
  }
}

}  // namespace glovebridge::core
