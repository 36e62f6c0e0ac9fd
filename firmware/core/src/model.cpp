#include "glovebridge/core/model.hpp"

#include "glovebridge/core/int_math.hpp"

namespace glovebridge::core {

void prepare_segments(Motion& m) {
  for (int k = 0; k < kMaxPoints; ++k) {
    m.segment[k] = {};
    m.segment_length[k] = 0;
    if (k + 1 >= m.point_count) continue;
    std::int64_t len2 = 0;
    for (int f = 0; f < kFingers; ++f) {
      const std::int32_t e = m.point[k + 1][f].raw - m.point[k][f].raw;
      m.segment[k][f] = e;
      len2 += std::int64_t{e} * e;
    }
    m.segment_length[k] = static_cast<std::int32_t>(isqrt64(static_cast<std::uint64_t>(len2)));
  }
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
}

}  // namespace glovebridge::core
