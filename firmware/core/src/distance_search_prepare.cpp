// What the distance search (distance_search.cpp) derives from a motion's
// points once, when the model is built, so that the step does not.
#include "glovebridge/core/distance_search.hpp"
#include "glovebridge/core/int_math.hpp"

namespace glovebridge::core {

namespace {

#if GLOVEBRIDGE_COARSE_SEARCH
// The Q4 copy of the points for the search's first pass (coarse_pass.hpp). A
// point beyond the sensor limit would not fit the int16 arithmetic there: such
// a motion keeps coarse_count 0 and is searched without the first pass.
void prepare_coarse(Motion& m) {
  constexpr std::int32_t kLimit = kSensorLimitDeg << 16;
  m.coarse = {};
  m.coarse_reach = {};
  m.coarse_count = 0;
  std::array<std::array<std::int16_t, kFingers>, kMaxPoints> q{};
  for (int k = 0; k < m.point_count; ++k)
    for (int f = 0; f < kFingers; ++f) {
      const std::int32_t v = m.point[k][f].raw;
      if (v > kLimit || v < -kLimit) return;
      // Rounded to nearest: |v / 2^12 - q| <= 1/2, the bound the search relies on.
      q[k][f] = static_cast<std::int16_t>((v + (1 << (kCoarseShift - 1))) >> kCoarseShift);
    }
  for (int k = 0; k < m.point_count; ++k) {
    auto& g = m.coarse[k / 4];
    const int j = k % 4;
    g[2 * j] = q[k][0];
    g[2 * j + 1] = q[k][1];
    g[8 + 2 * j] = q[k][2];
    g[8 + 2 * j + 1] = q[k][3];
    g[16 + 2 * j] = q[k][4];
  }
  for (int k = 0; k + 1 < m.point_count; ++k) {
    std::int64_t len2 = 0;  // each difference <= 16384, so the sum < 5 * 2^28
    for (int f = 0; f < kFingers; ++f) {
      const std::int64_t e = q[k + 1][f] - q[k][f];
      len2 += e * e;
    }
    // L' >= the coarse length + 3 (the floor root + 1 is above the length);
    // L' <= 36640, so L'(L' + 6) < 1.35e9 < 2^31.
    const std::int32_t l = static_cast<std::int32_t>(isqrt64(static_cast<std::uint64_t>(len2))) + 4;
    m.coarse_reach[k] = l * (l + 6);
  }
  m.coarse_count = m.point_count;
}
#else
void prepare_coarse(Motion&) {}
#endif

}  // namespace

void prepare_segments(Motion& m) {
  for (int k = 0; k < kMaxPoints; ++k) {
    m.segment_length[k] = 0;
    m.segment_inverse[k] = 0;
    if (k + 1 >= m.point_count) continue;
    std::int64_t len2 = 0;
    for (int f = 0; f < kFingers; ++f) {
      const std::int32_t e = m.point[k + 1][f].raw - m.point[k][f].raw;
      len2 += std::int64_t{e} * e;
    }
    m.segment_length[k] = static_cast<std::int32_t>(isqrt64(static_cast<std::uint64_t>(len2)));
    m.segment_inverse[k] = reciprocal32(static_cast<std::uint32_t>(m.segment_length[k]));
  }
  m.narrow = 1;
  for (int k = 0; k < m.point_count; ++k)
    for (const Q16 v : m.point[k])
      if (v.raw > (1 << 30) || v.raw < -(1 << 30)) m.narrow = 0;
  for (int c = 0; c < kMaxChunks; ++c) {
    m.chunk_centre[c] = {};
    m.chunk_radius[c] = 0;
    const int first = c * kChunkPoints;
    if (first >= m.point_count) continue;
    // Points of the chunk plus the far end of its last segment.
    const int last =
        first + kChunkPoints < m.point_count ? first + kChunkPoints : m.point_count - 1;
    // Centre: midpoint of the box around the points (a ball that holds every
    // point holds every segment between them, the segments being convex).
    for (int f = 0; f < kFingers; ++f) {
      std::int32_t lo = m.point[first][f].raw, hi = lo;
      for (int k = first; k <= last; ++k) {
        lo = m.point[k][f].raw < lo ? m.point[k][f].raw : lo;
        hi = m.point[k][f].raw > hi ? m.point[k][f].raw : hi;
      }
      m.chunk_centre[c][f] = lo + (hi - lo) / 2;
    }
    std::int64_t r2 = 0;
    for (int k = first; k <= last; ++k) {
      std::int64_t d2 = 0;
      for (int f = 0; f < kFingers; ++f) {
        const std::int64_t d = std::int64_t{m.point[k][f].raw} - m.chunk_centre[c][f];
        d2 += d * d;
      }
      r2 = d2 > r2 ? d2 : r2;
    }
    m.chunk_radius[c] = static_cast<std::int32_t>(isqrt64(static_cast<std::uint64_t>(r2))) + 1;
  }
  prepare_coarse(m);
}

}  // namespace glovebridge::core
