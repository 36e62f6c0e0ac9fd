#pragma once
// The model in double precision: what model files hold, what `glovectl fit`
// produces, what the double reference runs, and what is compiled into the
// fixed-point core model (compile.hpp). Equation numbers are METHOD.md's.
//
// Joint slots per finger, in the order of the joint CSV format:
//   slot 0 = joint 3 (MCP; thumb CMC), slot 1 = joint 2 (PIP; thumb MCP),
//   slot 2 = joint 1 (DIP; thumb IP).
// Flat joint index = finger * 3 + slot, fingers thumb, index, middle, ring, little.
#include <array>
#include <string>
#include <vector>

namespace glovebridge::model {

inline constexpr int kFingers = 5;
inline constexpr int kSlots = 3;
inline constexpr int kJoints = kFingers * kSlots;
inline constexpr int kCubicSlots = 2;  // cubics drive slots 0 and 1; slot 2 follows eq. 3

// Names of the 15 joints, in flat order (the joint CSV column names).
extern const std::array<const char*, kJoints> kJointNames;
extern const std::array<const char*, kFingers> kFingerNames;

enum class Method {
  mixed,     // eqs. 4-8 + eq. 3 (the paper's new method)
  baseline,  // eqs. 1-3, one motion only
  natural,   // glovebridge's method: smoothed S, filtered mix, per-motion joint maps
};

enum class MixDistance {
  polyline,  // distance to the polyline through the trajectory points (default)
  points,    // distance to the nearest sample point (the literal reading)
};

// Eq. 4: S = gain * counts + offset, counts the raw 12-bit reading.
struct Calibration {
  std::array<double, kFingers> gain{};    // degrees per count
  std::array<double, kFingers> offset{};  // degrees
};

// Eqs. 6/7: angle = c[0] + c[1] S + c[2] S^2 + c[3] S^3 (H, G, F, E), S in degrees.
// When the model clamps, S is held inside [s_min, s_max] (the range the cubic was
// fitted on) before evaluation.
struct Cubic {
  std::array<double, 4> c{};
  double s_min = -360.0;
  double s_max = 360.0;
};

// The natural method's map of one motion: angle_j = bias_j + sum_f w[j][f] S_f.
struct JointMap {
  std::array<std::array<double, kFingers>, kJoints> w{};
  std::array<double, kJoints> bias{};
};

struct Motion {
  std::string name;
  // Reference trajectory T_p in S-space, start (open) to end (completed).
  std::vector<std::array<double, kFingers>> trajectory;
  // cubic[finger][cubic slot]: slot 0 -> joint 3, slot 1 -> joint 2.
  std::array<std::array<Cubic, kCubicSlots>, kFingers> cubic{};
  JointMap map;  // used by Method::natural only
};

// The natural method's motion mix (core/model.hpp explains it): sigma 0 means
// the paper's inverse-distance ratios without a filter.
struct MixFilter {
  double sigma_deg = 0.0;
  double stay = 0.99;
};

// The natural method's 1-euro filter on S.
struct Smoothing {
  bool enabled = false;
  double rate_hz = 75.0;
  double min_cutoff_hz = 1.0;
  double beta = 0.01;  // Hz per degree/second
  double d_cutoff_hz = 1.0;
};

// Eq. 3, generalised per finger: joint1 = ratio * joint2 + offset (paper: 2/3, 0).
struct DipCoupling {
  std::array<double, kFingers> ratio{2.0 / 3, 2.0 / 3, 2.0 / 3, 2.0 / 3, 2.0 / 3};
  std::array<double, kFingers> offset{};
};

// Eqs. 1-3: joint3 = a S + b; joint1 = c joint3 + d; joint2 = joint1 / (2/3).
struct Baseline {
  std::array<double, kFingers> a{};
  std::array<double, kFingers> b{};
  std::array<double, kFingers> c{};
  std::array<double, kFingers> d{};
};

constexpr std::array<double, kJoints> filled(double v) {
  std::array<double, kJoints> a{};
  for (double& x : a) x = v;
  return a;
}

struct ModelSpec {
  std::string name = "unnamed";
  Method method = Method::mixed;
  MixDistance distance = MixDistance::polyline;
  bool clamp_cubics = false;  // false = the paper's literal form
  Calibration calibration;
  std::vector<Motion> motions;  // at most core::kMaxMotions, each at most kMaxPoints points
  DipCoupling dip;
  Baseline baseline;
  // The natural method: each joint held inside [angle_min, angle_max] (degrees).
  std::array<double, kJoints> angle_min = filled(-180.0);
  std::array<double, kJoints> angle_max = filled(180.0);
  MixFilter mix;
  Smoothing smooth;
  std::string provenance;  // free text: data, command, date
};

}  // namespace glovebridge::model
