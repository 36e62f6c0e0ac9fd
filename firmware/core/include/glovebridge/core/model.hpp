#pragma once
// The fixed-point model: a plain value type, no pointers, fixed capacities.
// Built from a model::ModelSpec by model::compile() on a host, or placed in
// flash as constants on a microcontroller. Formats are in docs/FIXED_POINT.md.
#include <array>
#include <cstdint>

#include "glovebridge/core/capacity.hpp"
#include "glovebridge/core/fixed.hpp"

namespace glovebridge::core {

// mixed: the paper (eqs. 4-8, eq. 3); baseline: eqs. 1-3; natural: glovebridge's
// own method (docs/ACCURACY.md): smoothed S, a filtered motion mix, per-motion
// affine maps from all five readings to every joint, anatomical ranges.
enum class Method : std::uint8_t { mixed, baseline, natural };
enum class MixDistance : std::uint8_t { polyline, points };

// S beyond this is saturated (degrees); trajectories lie inside it as well.
inline constexpr std::int32_t kSensorLimitDeg = 512;

// Eq. 4: S = gain * counts + offset.
struct Calibration {
  std::array<Q24, kFingers> gain{};    // degrees per count
  std::array<Q16, kFingers> offset{};  // degrees
};

// Eqs. 6/7 in the scaled variable x = S / 256 (so |x| <= 2 inside the sensor
// limit): angle = a[0] + a[1] x + a[2] x^2 + a[3] x^3, a[k] = c[k] * 256^k.
// x in Q24 has exactly the raw bits of S in Q16, so no shift is needed.
struct Cubic {
  std::array<Q12, 4> a{};
  Q16 s_min{Q16::from_int(-kSensorLimitDeg)};  // fitted range of S
  Q16 s_max{Q16::from_int(kSensorLimitDeg)};
};

// Points are grouped in chunks of kChunkPoints for the distance search: a chunk
// whose bounding ball is too far away to hold a nearer point is skipped whole.
inline constexpr int kChunkPoints = 8;
inline constexpr int kMaxChunks = (kMaxPoints + kChunkPoints - 1) / kChunkPoints;

// The distance search's coarse first pass (distance_search.cpp) pays where
// vector instructions back it: SSE2 on x86-64 (the paper 3 x 32 step from 5,575
// to 3,696 instructions when it came), NEON on aarch64 (generic vectors,
// coarse_pass_vector.cpp: 4,191 to about 3,500; its plain C++ loops had made
// it dearer, 6,301) and 32-bit ARM's SIMD32 multiply-adds on armhf
// (coarse_pass_simd32.cpp; plain C++ had made it dearer there too). The
// Cortex-M4 (M profile) leaves it out: its Q4 copy of the points would take
// 2.5 KiB of the image's flash with five motions, more than is free; it uses
// the chunk balls alone, with the same results. Chosen by measurement
// (docs/PERFORMANCE.md, issue 17). A build may set GLOVEBRIDGE_COARSE_SEARCH
// to 0 or 1 either way. Its backend (the file with the pass's loops) is chosen
// by firmware/core/CMakeLists.txt.
#ifndef GLOVEBRIDGE_COARSE_SEARCH
#if defined(__SSE2__) || defined(__aarch64__) || \
    (defined(__ARM_FEATURE_SIMD32) && !(defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M'))
#define GLOVEBRIDGE_COARSE_SEARCH 1
#else
#define GLOVEBRIDGE_COARSE_SEARCH 0
#endif
#endif

// Whether the distance search divides by the segments' stored reciprocals
// (exact, the same results) instead of by a 64-bit division: where that
// division is a library call. Chosen by measurement (docs/PERFORMANCE.md,
// issue 17): on armhf and the Cortex-M4 the reciprocals take a 3 x 32 paper
// step from about 15,300 and 14,200 instructions down (see there); x86-64
// and aarch64 divide in one instruction and keep it.
#ifndef GLOVEBRIDGE_DIVIDE_BY_RECIPROCAL
#if defined(__x86_64__) || defined(__aarch64__)
#define GLOVEBRIDGE_DIVIDE_BY_RECIPROCAL 0
#else
#define GLOVEBRIDGE_DIVIDE_BY_RECIPROCAL 1
#endif
#endif

// The search's coarse first pass works on the points in Q4 degrees (S.raw / 2^12
// rounded: inside +-8192 for points and S inside the sensor limit) as int16, in
// groups of 4 points, over a whole number of 16-point blocks.
inline constexpr int kCoarseShift = 12;
inline constexpr int kCoarseLanes = (kMaxPoints + 15) / 16 * 16;

struct Motion {
  std::uint8_t point_count = 0;
  std::array<std::array<Q16, kFingers>, kMaxPoints> point{};  // trajectory T_p in S-space
  // Derived by prepare_segments() (distance_search.hpp): segment k runs from
  // point k to point k+1; its floor length (its vector is the points'
  // difference, not stored: 2,560 bytes of the microcontroller's flash).
  std::array<std::int32_t, kMaxPoints> segment_length{};  // Q16 deg
  // reciprocal32(segment_length) (int_math.hpp): the search divides by the
  // length through it where a 64-bit division is a library call (armhf,
  // Cortex-M4; GLOVEBRIDGE_DIVIDE_BY_RECIPROCAL), with the same quotients.
  std::array<std::uint32_t, kMaxPoints> segment_inverse{};
  // Derived too: 1 when every point is within +-2^30 raw (16,384 degrees; a
  // compiled model's are inside the sensor limit), so that the search's
  // differences to an S inside the limit fit int32.
  std::uint8_t narrow = 0;
  // Derived too: chunk c holds points [8c, 8c + 8) and the segments leaving
  // them; its ball (centre, radius in Q16 deg, radius rounded up) contains all
  // of them, including the first point of the next chunk.
  std::array<std::array<std::int32_t, kFingers>, kMaxChunks> chunk_centre{};
  std::array<std::int32_t, kMaxChunks> chunk_radius{};
  // Derived too, for the coarse first pass: the points in Q4 degrees, group g
  // holding points 4g..4g+3 as fingers (0, 1) of each point, then (2, 3), then
  // (4, 0): the pairs a multiply-add instruction takes (0 past the last point);
  // and each segment's reach term L'(L' + 6) for the search's bound, L' its
  // length in those units rounded up, plus 3 (0 past the last segment).
  // coarse_count == point_count says they are filled; a model whose
  // derived fields were written out without them (or with a point beyond the
  // sensor limit) is searched by the chunks alone, with the same results.
#if GLOVEBRIDGE_COARSE_SEARCH
  std::uint8_t coarse_count = 0;
  alignas(16) std::array<std::array<std::int16_t, 24>, kCoarseLanes / 4> coarse{};
  alignas(16) std::array<std::int32_t, kCoarseLanes> coarse_reach{};
#endif
  // Eqs. 6/7 per finger and slot (the paper's methods; none in a natural-only build).
  std::array<std::array<Cubic, kCubicSlots>, kPaperFingers> cubic{};
};

// The natural method's joint map of one motion:
//   angle_j = bias_j + sum_f w_jf S_f + sum_f w2_jf (S_f / 100)^2.
// w in Q16 (degrees per degree of S; the compiler keeps |w| <= 64), bias Q16
// deg; w2 (Model::square) Q16 degrees per (100 degrees of S)^2, |w2| <= 1024.
struct JointMap {
  std::array<std::array<Q16, kFingers>, kJoints> w{};
  std::array<Q16, kJoints> bias{};
};
using SquareTerms = std::array<std::array<Q16, kFingers>, kJoints>;

// The natural method's motion mix: a forward (hidden Markov) filter over the
// motions. Each frame, motion p's likelihood is exp(-(l_p^2 - l_min^2) / (2
// sigma^2)) and the belief carries over with probability `stay` of keeping the
// motion (the rest spread evenly over the others), so one odd frame cannot
// flip grip and clamp. sigma = 0 selects the paper's inverse-distance ratios.
struct MixFilter {
  Q16 sigma{};       // degrees, > 0
  Fixed<30> stay{};  // 0..1, Q30: 1 - stay is small and must stay exact
  // Open-hand reset: while |S - open|^2 < reset_d2 the belief restarts from
  // even each frame (every grasp starts from an open hand, so a filter sticky
  // enough to hold a grasp still lets go of it when the hand opens).
  // reset_d2 in Q32 deg^2 (0: never); open in Q16 degrees.
  std::array<Q16, kFingers> open{};
  std::int64_t reset_d2 = 0;
  // Each motion's restart weight w (model::restart_weights: 1 / (key motions
  // x variants of its key), so a key motion with two variants does not start
  // a grasp with twice the share), Q30, summing to exactly 2^30. With them the
  // prior is stay b + (1 - stay) w: a change of motion is a fresh draw from
  // the weights, whose stationary belief they are. All zero (a model without
  // variants): the even restart 1 / count and the even spread (1 - stay) (1 -
  // b) / (count - 1) of a change to the other motions.
  std::array<std::int32_t, kMaxMotions> restart{};
};

// A 1-euro filter (Casiez, Roussel, Vogel, CHI 2012) on each S: an exponential
// smoother whose cut-off rises with the speed, so a still hand does not jitter
// and a moving one is not delayed. alpha = 2 pi fc / (2 pi fc + rate),
// fc = min_cutoff + beta |dS/dt|, dS/dt itself smoothed with d_alpha.
struct Smoothing {
  bool enabled = false;
  std::uint16_t rate_hz = 75;  // frame rate the filter is tuned for
  Q16 min_cutoff_hz{};
  Q24 beta{};           // Hz per degree/second (Q24: a small number that scales a large one)
  Fixed<30> d_alpha{};  // smoothing factor of the speed estimate, 0..1 (Q30: it is small)
};

struct Model {
  Method method = Method::mixed;
  MixDistance distance = MixDistance::polyline;
  bool clamp_cubics = false;  // evaluate each cubic only inside its fitted range
  Calibration calibration{};
  std::uint8_t motion_count = 0;
  std::array<Motion, kMaxMotions> motion{};
  // Eq. 3 per finger: joint 1 = ratio * joint 2 + offset.
  // (These and eqs. 1-3's below are empty in a natural-only build, kPaperMethods.)
  std::array<Q16, kPaperFingers> dip_ratio{};
  std::array<Q16, kPaperFingers> dip_offset{};
  // Eqs. 1-3 (baseline): joint 3 = a S + b, joint 1 = c joint 3 + d, joint 2 = 1.5 joint 1.
  std::array<Q16, kPaperFingers> base_a{}, base_b{}, base_c{}, base_d{};
  // The natural method (Method::natural); the mix and smoothing apply to it only.
  // Each distinct map once (model::compile): motion p blends map[map_of[p]],
  // so the variants of a key motion, which share its map, store it once.
  std::uint8_t map_count = 0;
  std::array<std::uint8_t, kMaxMotions> map_of{};
  std::array<JointMap, kMaxMaps> map{};
  // Each map's square terms; none in a build without kMapSquares (the
  // microcontroller's, short of flash), where model::compile refuses a model
  // that has them.
  std::array<SquareTerms, kMapSquares ? kMaxMaps : 0> square{};
  // False when every square term is zero (model::compile says so; a model
  // population fits, as the shipped one, has none): the joint maps then skip
  // the five products of zeros per joint and motion. True (the default) is
  // always right, only slower.
  bool map_squares = true;
  std::array<Q16, kJoints> angle_min{};  // anatomical range, degrees
  std::array<Q16, kJoints> angle_max{};
  MixFilter mix{};
  Smoothing smooth{};
};

}  // namespace glovebridge::core
