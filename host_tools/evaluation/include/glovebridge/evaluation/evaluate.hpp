#pragma once
// Runs an estimator over recorded trials through the simulated glove and
// scores it; cross-validation by subject on top.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glovebridge/evaluation/methods.hpp"
#include "glovebridge/evaluation/metrics.hpp"
#include "glovebridge/evaluation/user_range.hpp"
#include "glovebridge/fitting/fit.hpp"
#include "glovebridge/fitting/natural_fit.hpp"

namespace glovebridge::evaluation {

struct EvalOptions {
  double rate_hz = 100.0;         // frames are the trial resampled to this rate; 0 = raw rows
  double noise_deg = 0.0;         // Gaussian noise on S, per frame and finger
  double gain_error = 0.0;        // SD of a per-trial, per-finger relative gain error
  double offset_error_deg = 0.0;  // SD of a per-trial, per-finger offset error
  std::uint64_t seed = 1;         // noise is a function of (seed, trial), the same for every method
  // false: the estimator starts afresh on every trial (each recording starts
  // from an open hand). true: a session, as a board worn for an hour sees it:
  // one subject's trials play back to back without a reset, ordered by trial
  // number and then by file, so the grasps alternate; the estimator is reset
  // only when the subject changes. This is what a motion filter that is too
  // sticky to switch between grasps fails.
  bool continuous = false;
  // A user range calibration (user_range.hpp) when > 0: each person's first
  // trial, its first this many seconds of sensor readings (never the joints),
  // gives that person's gain and offset per finger onto `range_target`; every
  // frame of the person is then scored through them (the window included:
  // only its readings were used). run_method sets range_target from the
  // training population over the same window.
  double user_range_seconds = 0.0;
  bool user_range_gain = false;  // also match the span (gain), not only the open hand
  SensorSpan range_target;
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
  // `default` is the natural method unless `natural` is false (then the
  // paper's model as fitted, with --clamp/--dip as given).
  bool natural = true;
  fitting::NaturalOptions natural_options;
  // Leave-one-subject-out with a user calibration: the held-out subject's
  // trials with this number lend their sensor readings (never their joints) to
  // the natural method's trajectories, and every method is scored on the
  // subject's other trials. 0: none, every trial is scored.
  int calibration_trial = 0;
  // Nested cross-validation: before each outer fold is fitted, the natural
  // method's mix and map settings are chosen from `tune_grid` by an inner
  // cross-validation on that fold's training data only (the same protocol one
  // level down), never on its test trials.
  bool tune = false;
  std::vector<fitting::NaturalOptions> tune_grid;
  // What the inner cross-validation minimises: the mean inner RMS, or (for
  // the mix, whose job is naming the motion) the share of late frames whose
  // largest ratio is not the labelled motion, ties broken by the RMS. The
  // inner folds play back as `eval.continuous` says.
  enum class TuneBy { rms, dominant } tune_by = TuneBy::rms;
  EvalOptions eval;
};

// The grid `--tune` searches: sigma (25..400 deg) x stay (0.99..0.9999) x
// lambda_motion (0.01, 0.1): 30 candidates.
std::vector<fitting::NaturalOptions> default_tune_grid(const fitting::NaturalOptions& base);

// What a fold trains on: other people's recordings, the user's own (a
// personal model), the user's calibration recording (sensor readings only).
struct Training {
  std::vector<fitting::TrialData> population;
  std::vector<fitting::TrialData> personal;
  std::vector<fitting::TrialData> calibration;
};

// One method on `test`: the model is `model` when given, else fitted. Every
// method but `default` fits on the personal recordings when there are any,
// else on the population; `default` (natural) uses all three sets.
Metrics run_method(const Training& train, const std::vector<fitting::TrialData>& test,
                   const model::ModelSpec* model, const RunOptions& options);
// The same with population recordings only.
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

// Personal models, leave one trial out: for each subject and each trial number,
// fit on that subject's other trials (the natural method also on the other
// subjects, as its prior), test on the held-out trials. Folds are named
// "S3/2". Throws std::invalid_argument when a subject has fewer than two trial
// numbers.
std::vector<Fold> cross_validate_trials(const std::vector<fitting::TrialData>& trials,
                                        const RunOptions& options);

}  // namespace glovebridge::evaluation
