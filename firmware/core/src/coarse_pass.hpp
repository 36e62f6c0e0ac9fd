#pragma once
// The interface between the distance search (distance_search.cpp) and its
// coarse first pass's backend: one file per architecture under search_backend/,
// chosen by firmware/core/CMakeLists.txt (GLOVEBRIDGE_CORE_SEARCH_BACKEND).
// Every backend gives the same results, bit for bit; tests/core's
// test_distance_search.cpp checks the one built against the plain search.
//
// Q4 coordinates (S.raw / 2^12 rounded to nearest): each within +-8192, a
// difference within +-16384 (int16), its square at most 2^28 and a point's 5-D
// sum below 5 * 2^28 (int32).
#include <array>
#include <cstdint>

#include "glovebridge/core/model.hpp"
#include "glovebridge/core/normalise.hpp"

#if GLOVEBRIDGE_COARSE_SEARCH

namespace glovebridge::core::detail {

inline constexpr int kMaskWords = (kCoarseLanes + 63) / 64;
using Mask = std::array<std::uint64_t, kMaskWords>;

// S in Q4, in the lanes of Motion::coarse: fingers (0, 1) four times, then
// (2, 3) four times, then (4, 0) four times (the 0 is a zero lane, as in
// Motion::coarse). Aligned so that a backend may load it as three vectors.
struct CoarseS {
  alignas(16) std::array<std::int16_t, 24> lane{};
};

// S rounded to Q4 into those lanes; false when some S is beyond the sensor
// limit (normalise() keeps S inside it; a caller's S beyond it would not fit
// the int16 lanes), and then the search runs without the coarse pass.
bool coarse_sensors(const Sensors& s, CoarseS& sc);

// coarse_sensors in plain C++, for the backends without a vector version of it.
inline bool coarse_sensors_scalar(const Sensors& s, CoarseS& sc) {
  constexpr std::int32_t kLimit = kSensorLimitDeg << 16, kHalf = 1 << (kCoarseShift - 1);
  std::int16_t q[kFingers]{};
  for (int f = 0; f < kFingers; ++f) {
    const std::int32_t v = s[f].raw;
    if (v > kLimit || v < -kLimit) return false;
    q[f] = static_cast<std::int16_t>((v + kHalf) >> kCoarseShift);
  }
  for (int j = 0; j < 4; ++j) {
    sc.lane[2 * j] = q[0];
    sc.lane[2 * j + 1] = q[1];
    sc.lane[8 + 2 * j] = q[2];
    sc.lane[8 + 2 * j + 1] = q[3];
    sc.lane[16 + 2 * j] = q[4];
    sc.lane[16 + 2 * j + 1] = 0;
  }
  return true;
}

// w[k] = coarse squared distance to point k for k < lanes (INT32_MAX from n
// on, so that no lane past the points is ever a candidate); returns the least.
// lanes is n rounded up to a multiple of 16; w holds at least lanes values.
std::int32_t coarse_distances(const Motion& m, const CoarseS& sc, int n, int lanes,
                              std::int32_t* w);

// Bit k of `point`: w_k < t; of `both`: w_k and w_k+1 both below t2 + reach_k
// (computed as w - reach < t2, which cannot overflow). Needs w[lanes] (the lane
// after the last). The masks are ORed into, so the caller clears them.
void candidate_masks(const std::int32_t* w, const std::int32_t* reach, int lanes, std::int32_t t,
                     std::int32_t t2, Mask& point, Mask& both);

}  // namespace glovebridge::core::detail

#endif  // GLOVEBRIDGE_COARSE_SEARCH
