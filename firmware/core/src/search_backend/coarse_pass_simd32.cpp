// The distance search's coarse pass with 32-bit ARM's SIMD32 instructions
// (ARMv6 and later in A profile, the Cortex-M4's DSP extension; not NEON, so
// Debian's armhf baseline, VFPv3-D16, has them): SSUB16 takes two fingers'
// differences in one instruction and SMUAD/SMLAD square and sum them, so a
// point's coarse distance is three loads, three subtractions and three
// multiplies. Through GCC's ARM builtins (no header). Same results as
// coarse_pass_portable.cpp. firmware/core/CMakeLists.txt builds this file on
// 32-bit ARM (docs/PERFORMANCE.md, issue 17).
#include "../coarse_pass.hpp"

#if GLOVEBRIDGE_COARSE_SEARCH

// Only a build with the pass needs the instructions (core/model.hpp turns the
// pass off on an ARM without SIMD32, and then this file compiles to nothing).
#if !defined(__ARM_FEATURE_SIMD32) || !defined(__GNUC__)
#error "coarse_pass_simd32.cpp needs ARM SIMD32 and GCC: build coarse_pass_portable.cpp instead"
#endif

namespace glovebridge::core::detail {

namespace {

// Two int16 lanes as one 32-bit word, lane 0 in the low half (little endian,
// as SSUB16 and SMLAD number them).
std::int32_t pair_at(const std::int16_t* p) {
  std::int32_t v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace

bool coarse_sensors(const Sensors& s, CoarseS& sc) { return coarse_sensors_scalar(s, sc); }

std::int32_t coarse_distances(const Motion& m, const CoarseS& sc, int n, int lanes,
                              std::int32_t* w) {
  // S's pairs (0, 1), (2, 3) and (4, 0): the same in all four slots of a group.
  const std::int32_t s01 = pair_at(&sc.lane[0]), s23 = pair_at(&sc.lane[8]),
                     s40 = pair_at(&sc.lane[16]);
  // Point j of group q. Each difference within +-16384 (Q4 inside the sensor
  // limit): no lane wraps; each square below 2^28, the sum of five below
  // 5 * 2^28 < 2^31.
  const auto d2 = [s01, s23, s40](const std::array<std::int16_t, 24>& q, int j) {
    const std::int32_t d01 = __builtin_arm_ssub16(s01, pair_at(&q[2 * j]));
    const std::int32_t d23 = __builtin_arm_ssub16(s23, pair_at(&q[8 + 2 * j]));
    const std::int32_t d40 = __builtin_arm_ssub16(s40, pair_at(&q[16 + 2 * j]));
    return __builtin_arm_smlad(d40, d40,
                               __builtin_arm_smlad(d23, d23, __builtin_arm_smuad(d01, d01)));
  };
  std::int32_t least = INT32_MAX;
  // Whole groups of four points, then the last group's points, then INT32_MAX
  // in the lanes past them: no test per point.
  const int whole = n / 4;
  for (int g = 0; g < whole; ++g)
    for (int j = 0; j < 4; ++j) {
      const std::int32_t v = d2(m.coarse[g], j);
      w[4 * g + j] = v;
      least = v < least ? v : least;
    }
  for (int k = 4 * whole; k < n; ++k) {
    const std::int32_t v = d2(m.coarse[whole], k % 4);
    w[k] = v;
    least = v < least ? v : least;
  }
  for (int k = n; k < lanes; ++k) w[k] = INT32_MAX;
  return least;
}

void candidate_masks(const std::int32_t* w, const std::int32_t* reach, int lanes, std::int32_t t,
                     std::int32_t t2, Mask& point, Mask& both) {
  // Candidates are few, so one test per lane says whether a lane needs the
  // others: w_k - reach_k < t2 (segment k's first end) holds for every point
  // candidate too, since t < t2 (t2 - t = R^2 - lo + 3 R + 15 > 0, R above
  // sqrt(lo)) and reach_k >= 0. Five instructions a lane instead of building
  // both bits for each (about 20 on a 32-bit core without vector compares).
#pragma GCC unroll 4
  for (int k = 0; k < lanes; ++k) {
    const std::int32_t wk = w[k] - reach[k];  // no overflow: both in [0, 2^31)
    if (wk >= t2) [[likely]]
      continue;
    const std::uint64_t bit = std::uint64_t{1} << (k % 64);
    if (w[k] < t) point[k / 64] |= bit;
    if (w[k + 1] - reach[k] < t2) both[k / 64] |= bit;
  }
}

}  // namespace glovebridge::core::detail

#endif  // GLOVEBRIDGE_COARSE_SEARCH
