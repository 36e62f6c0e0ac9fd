// The distance search's coarse pass with SSE2 (any x86-64), through GCC's and
// Clang's vector types and builtins (no header): a multiply-add instruction
// squares and sums two fingers of four points at once. Same results as
// coarse_pass_portable.cpp. firmware/core/CMakeLists.txt builds this file on
// x86-64 only.
#include "vector_pass.hpp"

#if !defined(__SSE2__) || !(defined(__GNUC__) || defined(__clang__))
#error "coarse_pass_sse2.cpp needs SSE2 and GCC or Clang: build coarse_pass_portable.cpp instead"
#endif

#if GLOVEBRIDGE_COARSE_SEARCH

namespace glovebridge::core::detail {

using vector_pass::load;
using vector_pass::V4i;
using vector_pass::V8s;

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
  const V8s s01 = __builtin_ia32_packssdw128(q01, q01);
  const V8s s23 = __builtin_ia32_packssdw128(q23, q23);
  const V8s s4 = __builtin_ia32_packssdw128(q40, q40);
  __builtin_memcpy(sc.lane.data(), &s01, sizeof s01);
  __builtin_memcpy(sc.lane.data() + 8, &s23, sizeof s23);
  __builtin_memcpy(sc.lane.data() + 16, &s4, sizeof s4);
  return true;
}

std::int32_t coarse_distances(const Motion& m, const CoarseS& sc, int n, int lanes,
                              std::int32_t* w) {
  // pmaddwd: the squares of eight int16 lanes summed in pairs, in one instruction.
  return vector_pass::distances(m, sc, n, lanes, w,
                                [](V8s d) { return __builtin_ia32_pmaddwd128(d, d); });
}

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

}  // namespace glovebridge::core::detail

#endif  // GLOVEBRIDGE_COARSE_SEARCH
