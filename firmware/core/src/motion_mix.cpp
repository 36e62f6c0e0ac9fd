#include "glovebridge/core/motion_mix.hpp"

#include "glovebridge/core/int_math.hpp"

namespace glovebridge::core {

std::uint32_t distance_to_motion(const Motion& m, const Sensors& s, MixDistance how) {
  // Coordinates are Q16 degrees inside +-512 deg, so a difference is below 2^26
  // and a squared 5-D distance below 2^55 (Q32 deg^2): int64 holds every sum.
  const int n = m.point_count;
  if (n == 0) return UINT32_MAX;
  std::int64_t best = INT64_MAX;
  std::array<std::int32_t, kFingers> w{};
  for (int k = 0; k < n; ++k) {
    std::int64_t w2 = 0;
    for (int f = 0; f < kFingers; ++f) {
      w[f] = s[f].raw - m.point[k][f].raw;  // P - A_k
      w2 += std::int64_t{w[f]} * w[f];
    }
    if (w2 < best) best = w2;
    if (how != MixDistance::polyline || k + 1 == n) continue;
    const std::int32_t len = m.segment_length[k];
    if (len == 0) continue;  // repeated point: the point distance covers it
    std::int64_t dot = 0;    // (P - A_k) . (A_k+1 - A_k), Q32
    for (int f = 0; f < kFingers; ++f) dot += std::int64_t{w[f]} * m.segment[k][f];
    if (dot <= 0) continue;  // projection before A_k: point k is nearest
    // Projection length dot / |e| (Q16); beyond |e| the next point is nearest and
    // is taken at k + 1.
    const std::int64_t proj = dot / len;
    if (proj >= len) continue;
    // The foot of the perpendicular, A_k + t e with t = proj / |e| in Q24, and the
    // distance to it summed directly: |w|^2 - proj^2 would cancel badly close
    // to the trajectory, where the mix is decided.
    const std::int64_t t = (proj << 24) / len;
    std::int64_t d2 = 0;
    for (int f = 0; f < kFingers; ++f) {
      const std::int64_t r = w[f] - round_shift(std::int64_t{m.segment[k][f]} * t, 24);
      d2 += r * r;
    }
    if (d2 < best) best = d2;
  }
  // sqrt of Q32 deg^2 is Q16 deg; below 2^28 for any two points inside the limit.
  return isqrt64(static_cast<std::uint64_t>(best));
}

void mix_ratios(const Distances& l, int count, Ratios& r) {
  r = Ratios{};
  if (count <= 0) return;
  constexpr std::int32_t kOne = 1 << 16;
  int hits = 0;
  for (int p = 0; p < count; ++p) hits += (l[p] == 0);
  if (hits > 0) {
    // Exact hits share ratio 1; the remainder of an uneven split goes to the first.
    std::int32_t share = kOne / hits, rest = kOne - share * hits;
    for (int p = 0; p < count; ++p) {
      if (l[p] != 0) continue;
      r[p] = Q16::from_raw(share + rest);
      rest = 0;
    }
    return;
  }
  // 1/l_p as 2^46 / l_p (l_p >= 1 in Q16, so each <= 2^46 and the sum of up to
  // 16 <= 2^50); ratio = inv_p * 2^16 / sum fits in 63 bits.
  std::array<std::uint64_t, kMaxMotions> inv{};
  std::uint64_t sum = 0;
  for (int p = 0; p < count; ++p) {
    inv[p] = (std::uint64_t{1} << 46) / l[p];
    sum += inv[p];
  }
  std::int32_t total = 0;
  int largest = 0;
  for (int p = 0; p < count; ++p) {
    const std::uint64_t q = ((inv[p] << 16) + sum / 2) / sum;
    r[p] = Q16::from_raw(static_cast<std::int32_t>(q));
    total += r[p].raw;
    if (r[p].raw > r[largest].raw) largest = p;
  }
  // Rounding leaves the sum a few LSB off 1.0; the largest ratio absorbs it so
  // that blended coefficients stay an exact convex combination.
  r[largest] = Q16::from_raw(r[largest].raw + (kOne - total));
}

}  // namespace glovebridge::core
