#include "glovebridge/core/distance_search.hpp"

#include <array>
#include <bit>

#include "coarse_pass.hpp"
#include "glovebridge/core/int_math.hpp"

namespace glovebridge::core {

namespace {

constexpr std::int32_t raw_of(std::int32_t v) { return v; }
constexpr std::int32_t raw_of(Q16 v) { return v.raw; }

// The coordinate differences of the search. `Narrow` (int32): S inside the
// sensor limit (+-2^25 raw) and every point of the motion within +-2^30
// (Motion::narrow), so a difference is below 2^31 and each product is one 32 x
// 32 -> 64 multiply, which is what 32-bit ARM has (about a third of the
// search's instructions there, docs/PERFORMANCE.md, issue 17). `Wide` (int64):
// any S, for the few callers that pass one beyond the limit.
using Narrow = std::int32_t;
using Wide = std::int64_t;

// Squared distance from s to a point in Q16 degrees (a trajectory point or a
// chunk centre), Q32 deg^2. Narrow: a difference below 2^31, its square below
// 2^62; the search's own (inside the limit) below 2^26 and the 5-D sum below
// 2^55.
template <typename Diff, typename Coord>
std::int64_t d2_to(const std::array<Coord, kFingers>& q, const Sensors& s) {
  std::int64_t d2 = 0;
  for (int f = 0; f < kFingers; ++f) {
    const Diff w = static_cast<Diff>(s[f].raw) - raw_of(q[f]);
    d2 += std::int64_t{w} * w;
  }
  return d2;
}

// Squared distance to the inside of segment k when the foot of the
// perpendicular from s falls strictly inside it; INT64_MAX otherwise (then an
// end point is nearest, and the point distances cover it).
template <typename Diff>
std::int64_t d2_inside_segment(const Motion& m, int k, const Sensors& s) {
  const std::int64_t len = m.segment_length[k];
  if (len == 0) return INT64_MAX;  // repeated point, or k is the last point
  std::array<Diff, kFingers> w{};
  std::array<std::int32_t, kFingers> e{};  // the segment A_k+1 - A_k, Q16 (not stored: flash)
  std::int64_t dot = 0;                    // (P - A_k) . e, Q32
  for (int f = 0; f < kFingers; ++f) {
    w[f] = static_cast<Diff>(s[f].raw) - m.point[k][f].raw;
    e[f] = m.point[k + 1][f].raw - m.point[k][f].raw;
    dot += std::int64_t{w[f]} * e[f];
  }
  if (dot <= 0) return INT64_MAX;          // projection before A_k
  if (dot >= len * len) return INT64_MAX;  // beyond A_k+1: floor(dot / len) >= len
    // The projection length proj = floor(dot / len) (Q16, below len < 2^27) and
    // the foot A_k + t e with t = floor(proj 2^24 / len), Q24; the distance to
    // the foot is summed directly: |w|^2 - proj^2 would cancel badly close to
    // the trajectory, where the mix is decided.
#if GLOVEBRIDGE_DIVIDE_BY_RECIPROCAL
  const auto d = static_cast<std::uint32_t>(len);
  const std::uint32_t inv = m.segment_inverse[k];
  const std::int64_t proj = divide_by_reciprocal(static_cast<std::uint64_t>(dot), d, inv);
  const std::int64_t t = divide_by_reciprocal(static_cast<std::uint64_t>(proj) << 24, d, inv);
#else
  const std::int64_t proj = dot / len;
  const std::int64_t t = (proj << 24) / len;
#endif
  std::int64_t d2 = 0;
  for (int f = 0; f < kFingers; ++f) {
    const std::int64_t r = std::int64_t{w[f]} - round_shift(e[f] * t, 24);
    d2 += r * r;
  }
  return d2;
}

// The search without the coarse pass, for motions without coarse points: the
// chunks nearest first, skipping a chunk whose bounding ball cannot hold a
// nearer point and a segment whose lower bound cannot win. Returns the floor
// root of the exact smallest squared distance (Q16 degrees).
template <typename Diff>
std::uint32_t chunk_search(const Motion& m, const Sensors& s, MixDistance how) {
  const int n = m.point_count;
  const int chunks = (n + kChunkPoints - 1) / kChunkPoints;
  // Visit the chunks nearest first, so the best distance found early lets the
  // ball test skip most of the others.
  std::array<std::int64_t, kMaxChunks> centre_d2;
  std::array<std::uint8_t, kMaxChunks> order;
  for (int c = 0; c < chunks; ++c) {
    centre_d2[c] = d2_to<Diff>(m.chunk_centre[c], s);
    int i = c;  // insertion sort by distance
    while (i > 0 && centre_d2[order[i - 1]] > centre_d2[c]) {
      order[i] = order[i - 1];
      --i;
    }
    order[i] = static_cast<std::uint8_t>(c);
  }
  std::int64_t best = INT64_MAX;
  // An integer at or above sqrt(best) for the chunks' ball test: the root
  // table's start, without a division (sqrt_table_start: at most 1.3 % above
  // the root with the 8-bit table, 3.7 % with the microcontroller's 6). The
  // exact floor root is taken once, at the end: a root per improvement was
  // most of the search on targets without a 64-bit divide (armhf:
  // docs/PERFORMANCE.md, issue 17).
  std::int64_t best_above = INT32_MAX;
  std::int64_t best_at_above = INT64_MAX;
  std::array<std::int64_t, kChunkPoints + 1> w2;
  for (int i = 0; i < chunks; ++i) {
    const int c = order[i];
    // Every point or segment of the chunk is at least |P - centre| - radius r
    // away; skip the chunk when that cannot beat sqrt(best), i.e. when
    // |P - centre|^2 >= (sqrt(best) + r)^2 = best + 2 r sqrt(best) + r^2. With
    // `best_above` for sqrt(best) only the middle term is over by its 1.3 %,
    // so the test skips nearly every chunk an exact root would. (Below 2^58
    // for S inside the limit: best < 2^55, r and the root below 2^28.)
    const std::int64_t r = m.chunk_radius[c];
    if (best != INT64_MAX && centre_d2[c] >= best + (2 * best_above + r) * r) continue;
    const int first = c * kChunkPoints;
    const int end = first + kChunkPoints < n ? first + kChunkPoints : n;
    for (int k = first; k < end; ++k) {
      w2[k - first] = d2_to<Diff>(m.point[k], s);
      if (w2[k - first] < best) best = w2[k - first];
    }
    if (how == MixDistance::polyline) {
      // The last segment's far end is the next chunk's first point.
      if (end < n) w2[end - first] = d2_to<Diff>(m.point[end], s);
      const int seg_end = end < n ? end : n - 1;
      for (int k = first; k < seg_end; ++k) {
        // |P - F|^2 = w2_k - proj^2 = w2_k+1 - (|e| - proj)^2 >= max(w2) - |e|^2
        // for the foot F: a segment whose bound cannot win is skipped.
        const std::int64_t len1 = std::int64_t{m.segment_length[k]} + 1;  // > |e|
        const std::int64_t far =
            w2[k - first] > w2[k + 1 - first] ? w2[k - first] : w2[k + 1 - first];
        if (far - len1 * len1 >= best) continue;
        const std::int64_t d2 = d2_inside_segment<Diff>(m, k, s);
        if (d2 < best) best = d2;
      }
    }
    if (best != best_at_above) {  // the bound is only needed again when best moved
      best_above = static_cast<std::int64_t>(sqrt_table_start(static_cast<std::uint64_t>(best)));
      best_at_above = best;
    }
  }
  return isqrt64_search(static_cast<std::uint64_t>(best));
}

#if GLOVEBRIDGE_COARSE_SEARCH

// The search with a coarse first pass, in three steps.
// 1. Every point's squared distance w_k in Q4 coordinates (the backend's
//    coarse_distances, lo = min w, R = sqrt_above32(lo)).
// 2. A bound says which points and segments can hold the nearest place: points
//    with w_k < T = lo + 9 R + 21, segments whose two ends both have
//    w < T2 + reach_k with T2 = (R + 6)^2 (the backend's candidate_masks).
// 3. Only the candidates get the exact 64-bit distance: the same exact minimum
//    as the plain search's, since only places that cannot win are left out.
// Why the bound is safe, and why T, T2 and w - reach stay below 2^31:
// docs/FIXED_POINT.md, "The distance search".
std::int64_t coarse_search(const Motion& m, const Sensors& s, const detail::CoarseS& sc,
                           MixDistance how) {
  const int n = m.point_count;
  const int lanes = (n + 15) / 16 * 16;
  alignas(16) std::array<std::int32_t, kCoarseLanes + 4> w;
  const std::int32_t lo = detail::coarse_distances(m, sc, n, lanes, w.data());
  w[lanes] = INT32_MAX;
  // R strictly above sqrt(lo), which is what the bound below needs.
  const auto r = static_cast<std::int32_t>(root_above32(static_cast<std::uint32_t>(lo)));
  // T = lo + 9 R + 21 > (sqrt(lo) + 2 sqrt(5))^2 = lo + 4 sqrt(5) sqrt(lo) + 20.
  const std::int32_t t = lo + 9 * r + 21, t2 = (r + 6) * (r + 6);
  detail::Mask point{}, both{};
  detail::candidate_masks(w.data(), m.coarse_reach.data(), lanes, t, t2, point, both);
  const int words = (lanes + 63) / 64;
  std::int64_t best = INT64_MAX;
  for (int i = 0; i < words; ++i)
    for (std::uint64_t b = point[i]; b != 0; b &= b - 1) {
      const std::int64_t d2 = d2_to<Narrow>(m.point[64 * i + std::countr_zero(b)], s);
      best = d2 < best ? d2 : best;
    }
  if (how == MixDistance::polyline) {
    for (int i = 0; i < words; ++i) {
      for (std::uint64_t b = both[i]; b != 0; b &= b - 1) {
        const std::int64_t d2 = d2_inside_segment<Narrow>(m, 64 * i + std::countr_zero(b), s);
        best = d2 < best ? d2 : best;
      }
    }
  }
  return best;
}

#endif  // GLOVEBRIDGE_COARSE_SEARCH

// S inside the sensor limit, as normalise() gives it.
bool inside_limit(const Sensors& s) {
  constexpr std::int32_t kLimit = kSensorLimitDeg << 16;
  bool inside = true;
  for (const Q16 v : s) inside = inside && v.raw <= kLimit && v.raw >= -kLimit;
  return inside;
}

}  // namespace

std::uint32_t distance_to_motion(const Motion& m, const Sensors& s, MixDistance how) {
  const int n = m.point_count;
  if (n == 0) return UINT32_MAX;
#if GLOVEBRIDGE_COARSE_SEARCH
  detail::CoarseS sc;
  if (m.coarse_count == n && detail::coarse_sensors(s, sc)) {
    // sqrt of Q32 deg^2 is Q16 deg; below 2^28 for any two points inside the limit.
    return isqrt64_search(static_cast<std::uint64_t>(coarse_search(m, s, sc, how)));
  }
#endif
  return m.narrow && inside_limit(s) ? chunk_search<Narrow>(m, s, how)
                                     : chunk_search<Wide>(m, s, how);
}

}  // namespace glovebridge::core
