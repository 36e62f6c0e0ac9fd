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
}

}  // namespace glovebridge::core
