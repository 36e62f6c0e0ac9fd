#pragma once
// Runs an estimator over recorded trials through the simulated glove and
// scores it; cross-validation by subject on top.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glovebridge/evaluation/methods.hpp"
#include "glovebridge/evaluation/metrics.hpp"
#include "glovebridge/fitting/fit.hpp"

namespace glovebridge::evaluation {

struct EvalOptions {
  double rate_hz = 100.0;         // frames are the trial resampled to this rate; 0 = raw rows
  double noise_deg = 0.0;         // Gaussian noise on S, per frame and finger
  double gain_error = 0.0;        // SD of a per-trial, per-finger relative gain error
  double offset_error_deg = 0.0;  // SD of a per-trial, per-finger offset error
  std::uint64_t seed = 1;         // noise is a function of (seed, trial), the same for every method
};

// The trials through sensors_from_joints -> noise -> counts_from_sensors(cal) ->
// estimator, scored against the recorded joints. `motion_names` are the
// estimator's ratio slots (the model's motions), for the dominant-motion share.
Metrics evaluate(const std::vector<fitting::TrialData>& trials, FrameEstimator& estimator,
                 const model::Calibration& cal, const std::vector<std::string>& motion_names,
                 const EvalOptions& options);

struct RunOptions {
  EvalMethod method = EvalMethod::default_model;
  bool reference = false;  // the double reference instead of the fixed-point core
  fitting::FitOptions fit;
  EvalOptions eval;
};

// One method on `test`: the model is `model` when given, else fitted on `train`;
// `linear` is always fitted on `train`.
Metrics run_method(const std::vector<fitting::TrialData>& train,
                   const std::vector<fitting::TrialData>& test, const model::ModelSpec* model,
                   const RunOptions& options);

struct Fold {
  std::string name;  // the held-out subject
  Metrics metrics;
};

// Leave one subject out: for each subject, fit on the others, test on it.
// Throws std::invalid_argument when a trial has no subject or there are fewer than two.
std::vector<Fold> cross_validate_subjects(const std::vector<fitting::TrialData>& trials,
                                          const RunOptions& options);

}  // namespace glovebridge::evaluation
