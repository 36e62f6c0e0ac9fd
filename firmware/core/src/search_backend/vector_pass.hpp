#pragma once
// What the vector backends of the coarse pass share (coarse_pass_sse2.cpp,
// coarse_pass_vector.cpp): GCC's and Clang's vector types (no header) and the
// pass's distance loop, given the one step that differs: the squares of a
// vector of eight int16 differences, summed in pairs into four int32 lanes.
#include <cstdint>

#include "../coarse_pass.hpp"

#if GLOVEBRIDGE_COARSE_SEARCH

namespace glovebridge::core::detail::vector_pass {

using V8s = std::int16_t __attribute__((vector_size(16)));
using V4i = std::int32_t __attribute__((vector_size(16)));

template <typename V, typename T>
V load(const T* p) {
  V v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

// coarse_distances (coarse_pass.hpp) with `pair_squares` for the squares.
// Differences within +-16384 (int16), squares below 2^28, a point's sum
// below 5 * 2^28.
template <typename PairSquares>
std::int32_t distances(const Motion& m, const CoarseS& sc, int n, int lanes, std::int32_t* w,
                       PairSquares pair_squares) {
  const V8s s01 = load<V8s>(sc.lane.data()), s23 = load<V8s>(sc.lane.data() + 8),
            s4 = load<V8s>(sc.lane.data() + 16);
  const V4i none = {INT32_MAX, INT32_MAX, INT32_MAX, INT32_MAX};
  V4i lo = none;
  const auto group = [&](int g) __attribute__((always_inline)) {
    const std::int16_t* c = m.coarse[g].data();
    return pair_squares(s01 - load<V8s>(c)) + pair_squares(s23 - load<V8s>(c + 8)) +
           pair_squares(s4 - load<V8s>(c + 16));
  };
  const auto keep = [&](int g, V4i v) __attribute__((always_inline)) {
    __builtin_memcpy(w + 4 * g, &v, sizeof v);
    lo = v < lo ? v : lo;  // smin on NEON; a compare and three logic ops on SSE2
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

}  // namespace glovebridge::core::detail::vector_pass

#endif  // GLOVEBRIDGE_COARSE_SEARCH
