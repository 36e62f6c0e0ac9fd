// The distance search's coarse pass in plain C++: every target without a
// backend of its own, and x86-64 with -DGLOVEBRIDGE_CORE_SEARCH_BACKEND=portable.
// Same results as every backend.
#include "../coarse_pass.hpp"

#if GLOVEBRIDGE_COARSE_SEARCH

namespace glovebridge::core::detail {

bool coarse_sensors(const Sensors& s, CoarseS& sc) { return coarse_sensors_scalar(s, sc); }

std::int32_t coarse_distances(const Motion& m, const CoarseS& sc, int n, int lanes,
                              std::int32_t* w) {
  const auto& s = sc.lane;
  std::int32_t least = INT32_MAX;
  for (int k = 0; k < lanes; ++k) {
    const auto& g = m.coarse[k / 4];
    const int j = 2 * (k % 4);
    const std::int32_t d[kFingers] = {s[0] - g[j], s[1] - g[j + 1], s[8] - g[8 + j],
                                      s[9] - g[8 + j + 1], s[16] - g[16 + j]};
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

}  // namespace glovebridge::core::detail

#endif  // GLOVEBRIDGE_COARSE_SEARCH
