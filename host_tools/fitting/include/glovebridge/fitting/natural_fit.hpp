#pragma once
// Fitting the natural method (docs/ACCURACY.md, "The natural method"): per-motion
// affine maps from all five readings to every joint, shrunk toward one pooled
// map (ridge), the motion trajectories (the user's own when a calibration
// recording is given), anatomical joint ranges, the motion filter and the
// 1-euro smoothing of S.
#include <vector>

#include "glovebridge/fitting/dataset.hpp"
#include "glovebridge/fitting/fit.hpp"
#include "glovebridge/fitting/sensor_recording.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::fitting {

struct NaturalOptions {
  // Ridge strengths, as a multiple of the sample count, on the weights of S in
  // units of 100 degrees (the bias is not penalised).
  double lambda_pool = 0.01;      // the pooled map, toward zero
  double lambda_personal = 0.1;   // a personal pooled map, toward the population's
  double lambda_motion = 0.1;     // each motion's map, toward the pooled one
  double range_margin_deg = 5.0;  // beyond the 0.5 / 99.5 percentiles of the fitted angles
  model::MixFilter mix{50.0, 0.99};
  model::Smoothing smooth{true, 75.0, 1.0, 0.2, 1.0};
};

// The anatomical limits every fitted range is cut to (degrees, flexion
// positive), flat joint order; docs/ACCURACY.md gives their source.
extern const std::array<double, model::kJoints> kAnatomicalMin;
extern const std::array<double, model::kJoints> kAnatomicalMax;

// population: other people's recordings (joints known). personal: the user's
// own recordings with joints (a personal model; may be empty). calibration:
// the user's own readings of the key motions (a capture, or a trial's
// simulated readings), for the trajectories (may be empty).
// The cubics, eq. 3 and eqs. 1-3 are fitted too (fit_model on the personal
// recordings when given, else the population), so `paper` and `baseline` run
// from the same model.
model::ModelSpec fit_natural(const std::vector<TrialData>& population,
                             const std::vector<TrialData>& personal,
                             const std::vector<SensorRecording>& calibration, const FitOptions& fit,
                             const NaturalOptions& options);

}  // namespace glovebridge::fitting
