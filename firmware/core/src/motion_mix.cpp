#include "glovebridge/core/motion_mix.hpp"

#include "glovebridge/core/int_math.hpp"

namespace glovebridge::core {

namespace {

std::int64_t d2_to(const std::array<std::int32_t, kFingers>& q, const Sensors& s) {
  std::int64_t d2 = 0;
  for (int f = 0; f < kFingers; ++f) {
    const std::int64_t w = std::int64_t{s[f].raw} - q[f];
    d2 += w * w;
  }
  return d2;
}

std::int64_t d2_to_point(const Motion& m, int k, const Sensors& s) {
  std::int64_t d2 = 0;
  for (int f = 0; f < kFingers; ++f) {
    const std::int64_t w = std::int64_t{s[f].raw} - m.point[k][f].raw;
    d2 += w * w;
  }
  return d2;
}

// Squared distance to the inside of segment k when the foot of the
// perpendicular from s falls strictly inside it; INT64_MAX otherwise (then an
// end point is nearest, and the point distances cover it).
std::int64_t d2_inside_segment(const Motion& m, int k, const Sensors& s) {
  const std::int64_t len = m.segment_length[k];
  if (len == 0) return INT64_MAX;  // repeated point
  std::array<std::int64_t, kFingers> w{};
  std::int64_t dot = 0;  // (P - A_k) . (A_k+1 - A_k), Q32
  for (int f = 0; f < kFingers; ++f) {
    w[f] = std::int64_t{s[f].raw} - m.point[k][f].raw;
    dot += w[f] * m.segment[k][f];
  }
  if (dot <= 0) return INT64_MAX;       // projection before A_k
  const std::int64_t proj = dot / len;  // projection length, Q16
  if (proj >= len) return INT64_MAX;    // beyond A_k+1
  // The foot A_k + t e with t = proj / |e| in Q24, and the distance to it
  // summed directly: |w|^2 - proj^2 would cancel badly close to the
  // trajectory, where the mix is decided.
  const std::int64_t t = (proj << 24) / len;
  std::int64_t d2 = 0;
  for (int f = 0; f < kFingers; ++f) {
    const std::int64_t r = w[f] - round_shift(m.segment[k][f] * t, 24);
    d2 += r * r;
  }
  return d2;
}

}  // namespace

std::uint32_t distance_to_motion(const Motion& m, const Sensors& s, MixDistance how) {
  // Coordinates are Q16 degrees inside +-512 deg, so a difference is below 2^26
  // and a squared 5-D distance below 2^55 (Q32 deg^2): int64 holds every sum.
  const int n = m.point_count;
  if (n == 0) return UINT32_MAX;
  const int chunks = (n + kChunkPoints - 1) / kChunkPoints;
  // Visit the chunks nearest first, so the best distance found early lets the
  // ball test skip most of the others.
  std::array<std::int64_t, kMaxChunks> centre_d2;
  std::array<std::uint8_t, kMaxChunks> order;
  for (int c = 0; c < chunks; ++c) {
    centre_d2[c] = d2_to(m.chunk_centre[c], s);
    int i = c;  // insertion sort by distance
    while (i > 0 && centre_d2[order[i - 1]] > centre_d2[c]) {
      order[i] = order[i - 1];
      --i;
    }
    order[i] = static_cast<std::uint8_t>(c);
  }
  std::int64_t best = INT64_MAX;
  std::int64_t best_root = INT32_MAX;  // floor(sqrt(best)), so sqrt(best) < best_root + 1
  std::int64_t best_at_root = INT64_MAX;
  std::array<std::int64_t, kChunkPoints + 1> w2;
  for (int i = 0; i < chunks; ++i) {
    const int c = order[i];
    // Every point or segment of the chunk is at least |P - centre| - radius away;
    // skip the chunk when that cannot beat sqrt(best).
    const std::int64_t reach = best_root + 1 + m.chunk_radius[c];
    if (best != INT64_MAX && centre_d2[c] >= reach * reach) continue;
    const int first = c * kChunkPoints;
    const int end = first + kChunkPoints < n ? first + kChunkPoints : n;
    for (int k = first; k < end; ++k) {
      w2[k - first] = d2_to_point(m, k, s);
      if (w2[k - first] < best) best = w2[k - first];
    }
    if (how == MixDistance::polyline) {
      // The last segment's far end is the next chunk's first point.
      if (end < n) w2[end - first] = d2_to_point(m, end, s);
      const int seg_end = end < n ? end : n - 1;
      for (int k = first; k < seg_end; ++k) {
        // |P - F|^2 = w2_k - proj^2 = w2_k+1 - (|e| - proj)^2 >= max(w2) - |e|^2
        // for the foot F: a segment whose bound cannot win is skipped.
        const std::int64_t len1 = std::int64_t{m.segment_length[k]} + 1;  // > |e|
        const std::int64_t far =
            w2[k - first] > w2[k + 1 - first] ? w2[k - first] : w2[k + 1 - first];
        if (far - len1 * len1 >= best) continue;
        const std::int64_t d2 = d2_inside_segment(m, k, s);
        if (d2 < best) best = d2;
      }
    }
    if (best != best_at_root) {  // the root is only needed again when best moved
      best_root = isqrt64(static_cast<std::uint64_t>(best));
      best_at_root = best;
    }
  }
  // sqrt of Q32 deg^2 is Q16 deg; below 2^28 for any two points inside the limit.
  return static_cast<std::uint32_t>(best_root);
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
