#pragma once
// The natural method's three stages (model.hpp describes each model part):
// smooth S, filter the motion mix over time, map S to every joint per motion.
// The first two carry state from frame to frame: NaturalState, kept by the
// Estimator and cleared by Estimator::reset().
#include "glovebridge/core/joint_curves.hpp"
#include "glovebridge/core/model.hpp"
#include "glovebridge/core/motion_mix.hpp"
#include "glovebridge/core/normalise.hpp"
#include "glovebridge/core/output.hpp"

namespace glovebridge::core {

struct NaturalState {
  bool primed = false;  // false until the first frame has been seen
  Sensors s_hat{};      // smoothed S, Q16 degrees
  Sensors speed_hat{};  // smoothed dS/dt, Q16 degrees per second (saturated)
  // The mix filter's belief in Q30 (sums to 2^30): kept finer than the Q16
  // ratios it is reported as, so rounding does not pile up from frame to frame.
  std::array<std::int32_t, kMaxMotions> belief{};
};

// The 1-euro filter over s, in place. On the first frame s passes unchanged.
void smooth_sensors(const Smoothing& p, NaturalState& st, Sensors& s);

// The filtered motion mix from this frame's distances: belief' is the prior
// (stay, or move evenly to another motion) times each motion's likelihood,
// normalised to sum to exactly 1.0. Starts from an even belief, and starts
// again from it on every frame whose (smoothed) S is the open hand.
void filter_mix(const MixFilter& p, const Distances& l, const Sensors& s, int count,
                NaturalState& st, Ratios& r);

// Whether s is within the reset radius of the open hand (MixFilter).
bool hand_open(const MixFilter& p, const Sensors& s);

// Ratio-weighted sum of the motions' joint maps, each joint held inside
// [angle_min, angle_max]. Returns true when a joint was held.
bool map_joints(const Model& m, const Ratios& r, const Sensors& s, Angles& out);

}  // namespace glovebridge::core
