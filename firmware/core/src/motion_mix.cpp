#include "glovebridge/core/motion_mix.hpp"

#include <bit>

#include "glovebridge/core/int_math.hpp"

namespace glovebridge::core {

namespace {

constexpr std::int32_t raw_of(std::int32_t v) { return v; }
constexpr std::int32_t raw_of(Q16 v) { return v.raw; }

// Squared distance from s to a point in Q16 degrees (a trajectory point or a
// chunk centre), Q32 deg^2. Coordinates are inside +-512 deg (+-2^25), so a
// difference is below 2^26 and the 5-D sum below 2^55: int64 holds it.
template <typename Coord>
std::int64_t d2_to(const std::array<Coord, kFingers>& q, const Sensors& s) {
  std::int64_t d2 = 0;
  for (int f = 0; f < kFingers; ++f) {
    const std::int64_t w = std::int64_t{s[f].raw} - raw_of(q[f]);
    d2 += w * w;
  }
  return d2;
}

// Squared distance to the inside of segment k when the foot of the
// perpendicular from s falls strictly inside it; INT64_MAX otherwise (then an
// end point is nearest, and the point distances cover it).
std::int64_t d2_inside_segment(const Motion& m, int k, const Sensors& s) {
  const std::int64_t len = m.segment_length[k];
  if (len == 0) return INT64_MAX;  // repeated point, or k is the last point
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

// The search without the coarse pass, for motions without coarse points: the
// chunks nearest first, skipping a chunk whose bounding ball cannot hold a
// nearer point and a segment whose lower bound cannot win. Returns the exact
// smallest squared distance, and its floor root in `root`.
std::int64_t chunk_search(const Motion& m, const Sensors& s, MixDistance how, std::int64_t& root) {
  const int n = m.point_count;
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
      w2[k - first] = d2_to(m.point[k], s);
      if (w2[k - first] < best) best = w2[k - first];
    }
    if (how == MixDistance::polyline) {
      // The last segment's far end is the next chunk's first point.
      if (end < n) w2[end - first] = d2_to(m.point[end], s);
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
  root = best_root;
  return best;
}

#if GLOVEBRIDGE_COARSE_SEARCH

// The coarse pass. Q4 coordinates: each within +-8192, a difference within
// +-16384 (int16), its square at most 2^28 and a point's 5-D sum below 5 * 2^28
// (int32). Two versions of S's rounding and the two loops, with the same
// results: SSE2 (any x86-64; GCC's and Clang's vector types and builtins, no
// header), where a multiply-add instruction squares and sums two fingers of
// four points at once, and plain C++ for every other target (and for a build
// with GLOVEBRIDGE_CORE_PORTABLE, which tests it on x86).
inline constexpr int kMaskWords = (kCoarseLanes + 63) / 64;
using Mask = std::array<std::uint64_t, kMaskWords>;

#if defined(__SSE2__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(GLOVEBRIDGE_CORE_PORTABLE)

using V8s = std::int16_t __attribute__((vector_size(16)));
using V4i = std::int32_t __attribute__((vector_size(16)));

template <typename V, typename T>
V load(const T* p) {
  V v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

// S in Q4, in the lanes of Motion::coarse: fingers (0, 1) four times, (2, 3),
// (4, 0).
struct CoarseS {
  V8s s01, s23, s4;
};

// S rounded to Q4 into those lanes; false when some S is beyond the sensor
// limit (as the plain version below).
bool coarse_sensors(const Sensors& s, CoarseS& sc) {
  constexpr std::int32_t kLimit = kSensorLimitDeg << 16, kHalf = 1 << (kCoarseShift - 1);
  const V4i v = load<V4i>(s.data()), v4 = {s[4].raw, 0, 0, 0};
  const V4i limit = {kLimit, kLimit, kLimit, kLimit};
  const V4i out = (v > limit) | (v < -limit) | (v4 > limit) | (v4 < -limit);
  if ((out[0] | out[1] | out[2] | out[3]) != 0) return false;
  // Inside the limit, v + 2^11 cannot overflow.
  const V4i q = (v + kHalf) >> kCoarseShift, q4 = (v4 + kHalf) >> kCoarseShift;
  // Each lane fits int16, so the saturating pack is a plain narrowing.
  const V4i q01 = __builtin_ia32_pshufd(q, 0x44), q23 = __builtin_ia32_pshufd(q, 0xEE);
  const V4i q40 = __builtin_ia32_pshufd(q4, 0x44);  // (q4, 0, q4, 0)
  sc.s01 = __builtin_ia32_packssdw128(q01, q01);
  sc.s23 = __builtin_ia32_packssdw128(q23, q23);
  sc.s4 = __builtin_ia32_packssdw128(q40, q40);
  return true;
}

// w[k] = coarse squared distance to point k for k < lanes (INT32_MAX from n
// on, so that no lane past the points is ever a candidate); returns the least.
std::int32_t coarse_distances(const Motion& m, const CoarseS& sc, int n, int lanes,
                              std::int32_t* w) {
  const V8s s01 = sc.s01, s23 = sc.s23, s4 = sc.s4;
  const V4i none = {INT32_MAX, INT32_MAX, INT32_MAX, INT32_MAX};
  V4i lo = none;
  const auto group = [&](int g) {
    const std::int16_t* c = m.coarse[g].data();
    const V8s d01 = s01 - load<V8s>(c), d23 = s23 - load<V8s>(c + 8), d4 = s4 - load<V8s>(c + 16);
    return __builtin_ia32_pmaddwd128(d01, d01) + __builtin_ia32_pmaddwd128(d23, d23) +
           __builtin_ia32_pmaddwd128(d4, d4);
  };
  const auto keep = [&](int g, V4i v) {
    __builtin_memcpy(w + 4 * g, &v, sizeof v);
    const V4i less = v < lo;
    lo = (v & less) | (lo & ~less);
  };
  int g = 0;
  for (; g < n / 4; ++g) keep(g, group(g));
  // The group with the last points, and any after it: lanes past the points
  // become INT32_MAX (v >= 0, so v | INT32_MAX is INT32_MAX).
  const V4i count = {n, n, n, n};
  for (; g < lanes / 4; ++g) {
    const V4i index = {4 * g, 4 * g + 1, 4 * g + 2, 4 * g + 3};
    keep(g, group(g) | ((index >= count) & none));
  }
  std::int32_t least = lo[0];
  for (int j = 1; j < 4; ++j) least = lo[j] < least ? lo[j] : least;
  return least;
}

// Bit k of `point`: w_k < t; of `both`: w_k and w_k+1 both below t2 + reach_k.
// Needs w[lanes] (the lane after the last).
void candidate_masks(const std::int32_t* w, const std::int32_t* reach, int lanes, std::int32_t t,
                     std::int32_t t2, Mask& point, Mask& both) {
  const V4i tt = {t, t, t, t}, tt2 = {t2, t2, t2, t2};
  for (int b = 0; b < lanes; b += 16) {
    V4i p[4], q[4];
    for (int i = 0; i < 4; ++i) {
      const int k = b + 4 * i;
      const V4i wk = load<V4i>(w + k), next = load<V4i>(w + k + 1), rk = load<V4i>(reach + k);
      p[i] = wk < tt;
      q[i] = (wk - rk < tt2) & (next - rk < tt2);  // w < t2 + reach, without overflow
    }
    // Lane masks (-1 or 0) packed to bytes keep their sign: one bit per lane.
    const auto bits = [](const V4i* v) {
      return static_cast<std::uint64_t>(
          static_cast<std::uint16_t>(__builtin_ia32_pmovmskb128(__builtin_ia32_packsswb128(
              __builtin_ia32_packssdw128(v[0], v[1]), __builtin_ia32_packssdw128(v[2], v[3])))));
    };
    point[b / 64] |= bits(p) << (b % 64);
    both[b / 64] |= bits(q) << (b % 64);
  }
}

#else

using CoarseS = std::array<std::int16_t, kFingers>;

// S in Q4, rounded to nearest; false when some S is beyond the sensor limit
// (normalise() keeps S inside it; a caller's S beyond it would not fit the
// coarse pass's int16 lanes).
bool coarse_sensors(const Sensors& s, CoarseS& sc) {
  constexpr std::int32_t kLimit = kSensorLimitDeg << 16, kHalf = 1 << (kCoarseShift - 1);
  for (int f = 0; f < kFingers; ++f) {
    const std::int32_t v = s[f].raw;
    if (v > kLimit || v < -kLimit) return false;
    sc[f] = static_cast<std::int16_t>((v + kHalf) >> kCoarseShift);
  }
  return true;
}

std::int32_t coarse_distances(const Motion& m, const CoarseS& sc, int n, int lanes,
                              std::int32_t* w) {
  std::int32_t least = INT32_MAX;
  for (int k = 0; k < lanes; ++k) {
    const auto& g = m.coarse[k / 4];
    const int j = 2 * (k % 4);
    const std::int32_t d[kFingers] = {sc[0] - g[j], sc[1] - g[j + 1], sc[2] - g[8 + j],
                                      sc[3] - g[8 + j + 1], sc[4] - g[16 + j]};
    std::int32_t v = 0;
    for (const std::int32_t e : d) v += e * e;
    w[k] = k < n ? v : INT32_MAX;
    least = w[k] < least ? w[k] : least;
  }
  return least;
}

void candidate_masks(const std::int32_t* w, const std::int32_t* reach, int lanes, std::int32_t t,
                     std::int32_t t2, Mask& point, Mask& both) {
  for (int k = 0; k < lanes; ++k) {
    const std::uint64_t bit = std::uint64_t{1} << (k % 64);
    if (w[k] < t) point[k / 64] |= bit;
    if (w[k] - reach[k] < t2 && w[k + 1] - reach[k] < t2) both[k / 64] |= bit;
  }
}

#endif

// The search with a coarse first pass, in three steps.
// 1. Every point's squared distance w_k in Q4 coordinates (coarse_distances).
// 2. A bound says which points and segments can hold the nearest place. In Q4
//    units, rounding moves each coordinate of S and of every point by at most
//    1/2: a difference vector moves by at most sqrt(5) < 2.24, so a true
//    distance and its coarse counterpart differ by at most sqrt(5), and a true
//    segment length |e| is at most its coarse length Lc + sqrt(5).
//    The coarsely nearest point, Dc* = sqrt(min w), is truly at most
//    Dc* + sqrt(5) < R + sqrt(5) away (R = sqrt_above32(min w) > Dc*), so the
//    answer is too; it is an upper bound U.
//    Points: one with Dc_k >= Dc* + 2 sqrt(5) is truly at least Dc* + sqrt(5)
//    away, no nearer than the coarsely nearest point, so the candidates are
//    w_k < T with T = lo + 9 R + 21 > (Dc* + 2 sqrt(5))^2 (lo = min w).
//    Segments (only the inside: an end is nearest otherwise, and the points
//    cover that): with the foot F inside, |P - F|^2 >= W - |e|^2 for W the
//    larger true squared distance of the two ends (|P - F|^2 = W_k - proj^2,
//    proj <= |e|, and the same from the other end). With Dc the larger coarse
//    distance of the ends and L' = ceil(Lc) + 3 >= |e|:
//      |P - F|^2 >= (Dc - sqrt(5))^2 - L'^2,
//    which is >= (R + 3)^2 (so |P - F| >= R + 3 > U + 0.76) when
//      Dc - 3 >= sqrt((R + 3)^2 + L'^2),
//    which holds when w >= X + 6 sqrt(X) + 9 with X = (R + 3)^2 + L'^2, and so,
//    with sqrt(X) <= R + 3 + L', when w >= (R + 6)^2 + L'(L' + 6). A segment is
//    a candidate when both ends have w below T2 + reach_k, T2 = (R + 6)^2,
//    reach_k = L'(L' + 6) (Motion::coarse_reach). The margin of 0.76 Q4 units
//    (3,000 Q16 steps) covers the rounding of the exact foot (a few steps).
// 3. Only the candidates get the exact 64-bit distance. The result is the same
//    exact minimum as the plain search's: only places that cannot win are left out.
// w < 5 * 2^28, so R <= 36644, T < 5 * 2^28 + 9 * 36644 + 21, T2 <= 36650^2 and
// reach <= 36640 * 36646: each below 2^31, and w - reach does not overflow.
std::int64_t coarse_search(const Motion& m, const Sensors& s, const CoarseS& sc, MixDistance how) {
  const int n = m.point_count;
  const int lanes = (n + 15) / 16 * 16;
  alignas(16) std::array<std::int32_t, kCoarseLanes + 4> w;
  const std::int32_t lo = coarse_distances(m, sc, n, lanes, w.data());
  w[lanes] = INT32_MAX;
  const auto r = static_cast<std::int32_t>(sqrt_above32(static_cast<std::uint32_t>(lo)));
  // T = lo + 9 R + 21 > (sqrt(lo) + 2 sqrt(5))^2 = lo + 4 sqrt(5) sqrt(lo) + 20.
  const std::int32_t t = lo + 9 * r + 21, t2 = (r + 6) * (r + 6);
  Mask point{}, both{};
  candidate_masks(w.data(), m.coarse_reach.data(), lanes, t, t2, point, both);
  const int words = (lanes + 63) / 64;
  std::int64_t best = INT64_MAX;
  for (int i = 0; i < words; ++i)
    for (std::uint64_t b = point[i]; b != 0; b &= b - 1) {
      const std::int64_t d2 = d2_to(m.point[64 * i + std::countr_zero(b)], s);
      best = d2 < best ? d2 : best;
    }
  if (how == MixDistance::polyline) {
    for (int i = 0; i < words; ++i) {
      for (std::uint64_t b = both[i]; b != 0; b &= b - 1) {
        const std::int64_t d2 = d2_inside_segment(m, 64 * i + std::countr_zero(b), s);
        best = d2 < best ? d2 : best;
      }
    }
  }
  return best;
}

#endif  // GLOVEBRIDGE_COARSE_SEARCH

}  // namespace

std::uint32_t distance_to_motion(const Motion& m, const Sensors& s, MixDistance how) {
  const int n = m.point_count;
  if (n == 0) return UINT32_MAX;
#if GLOVEBRIDGE_COARSE_SEARCH
  CoarseS sc;
  if (m.coarse_count == n && coarse_sensors(s, sc)) {
    // sqrt of Q32 deg^2 is Q16 deg; below 2^28 for any two points inside the limit.
    return isqrt64_near(static_cast<std::uint64_t>(coarse_search(m, s, sc, how)));
  }
#endif
  std::int64_t root = 0;
  chunk_search(m, s, how, root);
  return static_cast<std::uint32_t>(root);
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
