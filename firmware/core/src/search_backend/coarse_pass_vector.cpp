// The distance search's coarse pass in GCC's and Clang's generic vector types
// (no header, no target builtin), which the compiler maps to the target's
// SIMD: NEON on aarch64, where the plain loops of coarse_pass_portable.cpp made
// the pass dearer than the search it saves (docs/PERFORMANCE.md, issue 17).
// Same results as every backend. firmware/core/CMakeLists.txt builds this file
// on aarch64.
#include "vector_pass.hpp"

#if !(defined(__GNUC__) || defined(__clang__))
#error "coarse_pass_vector.cpp needs GCC or Clang: build coarse_pass_portable.cpp instead"
#endif

#if GLOVEBRIDGE_COARSE_SEARCH

namespace glovebridge::core::detail {

namespace {

using vector_pass::load;
using vector_pass::V4i;
using vector_pass::V8s;
using V8i = std::int32_t __attribute__((vector_size(32)));
using V2u = std::uint64_t __attribute__((vector_size(16)));

// The squares of d's eight int16 lanes, widened, summed in pairs: lanes
// (2i, 2i + 1) are two fingers of point i, so the result is each of the four
// points' share (a multiply-add of pairs, as SSE2's pmaddwd).
V4i pair_squares(V8s d) {
  const V8i x = __builtin_convertvector(d, V8i);
  const V8i sq = x * x;
  return __builtin_shufflevector(sq, sq, 0, 2, 4, 6) + __builtin_shufflevector(sq, sq, 1, 3, 5, 7);
}

// One bit per lane of a comparison's result (-1 or 0): lane i to bit i.
std::uint64_t lane_bits(V4i v) {
  const V4i bit = {1, 2, 4, 8};
  const V4i m = v & bit;
  return static_cast<std::uint64_t>(m[0] | m[1] | m[2] | m[3]);
}

// The groups with a candidate, kept out of the loop (rare: a few lanes of 32
// a search), so that the compiler does not compute every group's bits ahead
// of the test that skips them.
[[gnu::noinline, gnu::cold]] void add_bits(V4i p, V4i q, int k, Mask& point, Mask& both) {
  point[k / 64] |= lane_bits(p) << (k % 64);
  both[k / 64] |= lane_bits(q) << (k % 64);
}

}  // namespace

bool coarse_sensors(const Sensors& s, CoarseS& sc) { return coarse_sensors_scalar(s, sc); }

std::int32_t coarse_distances(const Motion& m, const CoarseS& sc, int n, int lanes,
                              std::int32_t* w) {
  return vector_pass::distances(m, sc, n, lanes, w, [](V8s d) { return pair_squares(d); });
}

void candidate_masks(const std::int32_t* w, const std::int32_t* reach, int lanes, std::int32_t t,
                     std::int32_t t2, Mask& point, Mask& both) {
  const V4i tt = {t, t, t, t}, tt2 = {t2, t2, t2, t2};
  for (int k = 0; k < lanes; k += 4) {
    const V4i wk = load<V4i>(w + k), next = load<V4i>(w + k + 1), rk = load<V4i>(reach + k);
    const V4i p = wk < tt;
    const V4i q = (wk - rk < tt2) & (next - rk < tt2);  // w < t2 + reach, without overflow
    // Most groups hold no candidate: one test of both masks' 128 bits skips them.
    const V2u any = reinterpret_cast<V2u>(p | q);
    if ((any[0] | any[1]) != 0) add_bits(p, q, k, point, both);
  }
}

}  // namespace glovebridge::core::detail

#endif  // GLOVEBRIDGE_COARSE_SEARCH
