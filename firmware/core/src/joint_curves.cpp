#include "glovebridge/core/joint_curves.hpp"

namespace glovebridge::core {
namespace {

constexpr std::int64_t raw_of(std::int64_t v) { return v; }
constexpr std::int64_t raw_of(Q12 v) { return v.raw; }

// Horner in x = S / 256: Q24, whose raw bits are S's in Q16, so |x| <= 2 inside
// the sensor limit. On Q12 coefficients each within int32 (a model's own, or a
// convex mix of them) the Q12 accumulator obeys |acc| <= 2 |acc'| + |a_k| + 1,
// so it stays below 15 * 2^31 + 3 < 2^35 and acc * x below 2^60: no overflow.
// Not saturated here: each caller saturates once, at the end.
template <typename Coefficients>
std::int64_t horner_q12(const Coefficients& a, std::int64_t x_q24) {
  std::int64_t acc = raw_of(a[3]);
  for (int k = 2; k >= 0; --k) acc = round_shift(acc * x_q24, 24) + raw_of(a[k]);
  return acc;
}

// Q12 (below 2^39 at every caller) to Q16, with the one saturation: saturating
// in Q12 first and then in Q16 would give the same.
Q16 q12_to_q16(std::int64_t v) { return Q16::from_raw(saturate32(v * 16)); }

}  // namespace

Q16 eval_cubic(const std::array<Q12, 4>& a, Q16 s) { return q12_to_q16(horner_q12(a, s.raw)); }

void blend_coefficients(const Model& model, const Ratios& r, const Sensors& s, Angles& out) {
  // Eq. 8: ratio Q16 * coefficient Q12 summed in 64 bits (each product below
  // 2^17 * 2^31 = 2^48, a sum of 16 below 2^52), back to Q12. The ratios are
  // >= 0 and sum to 1, so each mix lies between the motions' coefficients and
  // fits 32 bits without a saturation. Motion by motion, so that a motion with
  // ratio 0 (another one hit exactly) costs nothing and the ten cubics' sums
  // are one straight run per motion; integer sums in any order are the same.
  // The first motion with a ratio sets the sums and the others add to them:
  // no clear first (a memset call of 320 bytes on armhf; issue 17). The ratios
  // sum to 1, so some motion has one; without (no motions) the sums are 0.
  std::array<std::array<std::int64_t, 4>, kFingers * kCubicSlots> sum;
  auto add = [&sum, &model, &r]<bool First>(int p) {
    const std::int64_t ratio = r[p].raw;
    const auto& cubic = model.motion[p].cubic;
    for (int f = 0; f < kFingers; ++f)
      for (int j = 0; j < kCubicSlots; ++j)
        for (int k = 0; k < 4; ++k) {
          const std::int64_t term = ratio * cubic[f][j].a[k].raw;
          auto& c = sum[f * kCubicSlots + j][k];
          c = First ? term : c + term;
        }
  };
  int p = 0;
  while (p < model.motion_count && r[p].raw == 0) ++p;
  if (p == model.motion_count)
    sum = {};
  else
    add.template operator()<true>(p++);
  for (; p < model.motion_count; ++p)
    if (r[p].raw != 0) add.template operator()<false>(p);
  for (int f = 0; f < kFingers; ++f) {
    for (int j = 0; j < kCubicSlots; ++j) {
      const auto& c = sum[f * kCubicSlots + j];
      const std::array<std::int64_t, 4> mixed = {round_shift(c[0], 16), round_shift(c[1], 16),
                                                 round_shift(c[2], 16), round_shift(c[3], 16)};
      out[f * kSlots + j] = q12_to_q16(horner_q12(mixed, s[f].raw));
    }
  }
}

namespace {

// One motion's ten cubics, each at S (held inside its fitted range when Clamp),
// times the ratio, added to sum (Q28). Returns true when some S was held.
template <bool Clamp>
bool add_motion_angles(const Motion& m, std::int64_t ratio, const Sensors& s,
                       std::array<std::int64_t, kFingers * kCubicSlots>& sum) {
  bool clamped = false;
  for (int f = 0; f < kFingers; ++f) {
    for (int j = 0; j < kCubicSlots; ++j) {
      const Cubic& c = m.cubic[f][j];
      Q16 x = s[f];
      if constexpr (Clamp) {
        const Q16 held = clamp(x, c.s_min, c.s_max);
        clamped |= held != x;
        x = held;
      }
      sum[f * kCubicSlots + j] += ratio * horner_q12(c.a, x.raw);
    }
  }
  return clamped;
}

}  // namespace

bool blend_angles(const Model& model, const Ratios& r, const Sensors& s, Angles& out) {
  // Ratio Q16 * angle Q12 summed in 64 bits: Q28, below 2^16 * 2^35 * 16
  // motions = 2^55. Motion by motion, as blend_coefficients; each motion's
  // angle is left unsaturated (it is within 2^35), the mix saturated once.
  std::array<std::int64_t, kFingers * kCubicSlots> sum{};
  bool clamped = false;
  for (int p = 0; p < model.motion_count; ++p) {
    const std::int64_t ratio = r[p].raw;
    if (ratio == 0) continue;
    clamped |= model.clamp_cubics ? add_motion_angles<true>(model.motion[p], ratio, s, sum)
                                  : add_motion_angles<false>(model.motion[p], ratio, s, sum);
  }
  for (int f = 0; f < kFingers; ++f)
    for (int j = 0; j < kCubicSlots; ++j)
      out[f * kSlots + j] = q12_to_q16(round_shift(sum[f * kCubicSlots + j], 16));
  return clamped;
}

}  // namespace glovebridge::core
