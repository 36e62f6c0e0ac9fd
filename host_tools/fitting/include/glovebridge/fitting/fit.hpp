#pragma once
// `glovectl fit`: a model::ModelSpec from joint recordings (METHOD.md 3.2, 3.3
// and the baseline's eqs. 1-3), plus the `linear` comparison method.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "glovebridge/core/capacity.hpp"
#include "glovebridge/fitting/dataset.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::fitting {

// How the samples behind each motion's cubics (eqs. 6, 7) are paired.
enum class Pairing {
  pooled,  // every (S_i, angle) sample of every trial of the motion
  time,    // the paper: the averaged angle trajectory against the averaged
           // S trajectory, point by point in normalised time (K pairs)
};

// Eq. 3's DIP coupling.
enum class DipFit {
  paper,   // joint1 = 2/3 joint2
  fitted,  // ratio and offset per finger by least squares over all samples
};

struct FitOptions {
  int points = 32;  // K, trajectory points per motion (at most core::kMaxPoints)
  Pairing pairing = Pairing::pooled;
  DipFit dip = DipFit::paper;
  double rate_hz = 100.0;  // resampling of the samples behind pooled fits; 0 = raw rows
  bool clamp_cubics = false;
  model::MixDistance distance = model::MixDistance::polyline;
  model::Calibration calibration = default_calibration();
  std::string name = "fitted";
  std::string provenance;

  // Eq. 4 for the simulated glove: 0.1 degree per count and -100 degrees at
  // count 0 cover S from -100 to 309.5 degrees in 12 bits (the West data
  // spans -72 to 227).
  static model::Calibration default_calibration();
};

inline constexpr int kMaxMotions = core::kMaxMotions;  // the core's capacities
inline constexpr int kMaxPoints = core::kMaxPoints;

// Motions are the trials' labels, in sorted order. Throws std::invalid_argument
// on unusable input (no labelled trials, too many motions, K out of range).
model::ModelSpec fit_model(const std::vector<TrialData>& trials, const FitOptions& options);

// Averaged trajectory of one motion: per trial resampled to K points of
// normalised time, then the mean over trials. Exposed for tests.
std::vector<Joints> average_trajectory(const std::vector<const TrialData*>& trials, int points);

// `linear`: the 15 joints as an affine map of the 5 readings, fitted by least
// squares over all (resampled) samples. Host-side only: not a core model.
struct LinearMap {
  Eigen::Matrix<double, model::kJoints, model::kFingers + 1> w =
      Eigen::Matrix<double, model::kJoints, model::kFingers + 1>::Zero();  // last column = bias
  Joints apply(const Sensors& s) const;
};
LinearMap fit_linear(const std::vector<TrialData>& trials, double rate_hz);

}  // namespace glovebridge::fitting
