#include "glovebridge/evaluation/evaluate.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>

#include "glovebridge/fitting/resample.hpp"

namespace glovebridge::evaluation {
namespace {

// FNV-1a: a stable seed per trial, so every method and every fold sees the
// same noise on the same trial (a paired comparison).
std::uint64_t trial_seed(std::uint64_t seed, const fitting::TrialData& t) {
  std::uint64_t h = 1469598103934665603ull ^ seed;
  for (unsigned char c : t.origin) h = (h ^ c) * 1099511628211ull;
  return h;
}

int argmax(const Prediction& p) {
  int best = 0;
  for (int i = 1; i < p.motion_count && i < kMaxRatios; ++i)
    if (p.ratio[static_cast<std::size_t>(i)] > p.ratio[static_cast<std::size_t>(best)]) best = i;
  return best;
}

}  // namespace

Metrics evaluate(const std::vector<fitting::TrialData>& trials, FrameEstimator& estimator,
                 const model::Calibration& cal, const std::vector<std::string>& motion_names,
                 const EvalOptions& options) {
  Metrics m;
  for (const fitting::TrialData& raw : trials) {
    const fitting::TrialData trial = fitting::resample_uniform(raw, options.rate_hz);
    std::mt19937_64 rng(trial_seed(options.seed, raw));
    sim::SensorNoise noise;
    noise.sigma_deg = options.noise_deg;
    std::normal_distribution<double> unit(0.0, 1.0);
    for (int f = 0; f < model::kFingers; ++f) {
      noise.gain_error[static_cast<std::size_t>(f)] = options.gain_error * unit(rng);
      noise.offset_error[static_cast<std::size_t>(f)] = options.offset_error_deg * unit(rng);
    }
    estimator.reset();
    const double t0 = trial.t.front();
    const double duration = trial.t.back() - t0;
    const std::size_t n = trial.t.size();
    Prediction p;
    for (std::size_t k = 0; k < n; ++k) {
      sim::SensorVector s = sim::sensors_from_joints(trial.joints[k]);
      if (options.noise_deg > 0 || options.gain_error > 0 || options.offset_error_deg > 0)
        s = sim::apply_noise(s, noise, rng);
      estimator.step(sim::counts_from_sensors(cal, s), p);
      m.add_frame(trial.joints[k], p.angle, trial.motion);
      if (p.motion_count > 0) m.has_ratios = true;
      // Second half by normalised time (by row when the trial has no duration).
      const double u = duration > 0 ? (trial.t[k] - t0) / duration
                                    : static_cast<double>(k) /
                                          static_cast<double>(std::max<std::size_t>(n - 1, 1));
      if (p.motion_count > 0 && !trial.motion.empty() && u >= 0.5) {
        const int best = argmax(p);
        const bool hit = static_cast<std::size_t>(best) < motion_names.size() &&
                         motion_names[static_cast<std::size_t>(best)] == trial.motion;
        m.dominant.frames += 1;
        m.dominant.hits += hit ? 1 : 0;
        HitCount& h = m.dominant_by_motion[trial.motion];
        h.frames += 1;
        h.hits += hit ? 1 : 0;
      }
    }
  }
  return m;
}

Metrics run_method(const std::vector<fitting::TrialData>& train,
                   const std::vector<fitting::TrialData>& test, const model::ModelSpec* given,
                   const RunOptions& options) {
  model::ModelSpec fitted;
  if (given) {
    fitted = *given;
  } else if (needs_model(options.method)) {
    fitted = fitting::fit_model(train, options.fit);
  } else {
    fitted.calibration = options.fit.calibration;
  }
  std::unique_ptr<FrameEstimator> est;
  if (options.method == EvalMethod::linear) {
    est =
        make_linear_estimator(fitting::fit_linear(train, options.fit.rate_hz), fitted.calibration);
  } else {
    const model::ModelSpec spec = spec_for(options.method, fitted);
    est = options.reference ? make_reference_estimator(spec) : make_core_estimator(spec);
  }
  std::vector<std::string> names;
  for (const auto& motion : fitted.motions) names.push_back(motion.name);
  return evaluate(test, *est, fitted.calibration, names, options.eval);
}

std::vector<Fold> cross_validate_subjects(const std::vector<fitting::TrialData>& trials,
                                          const RunOptions& options) {
  for (const auto& t : trials)
    if (t.subject.empty())
      throw std::invalid_argument(t.origin +
                                  ": no subject (name files S<k>_... or add a `subject` column)");
  const std::vector<std::string> subjects = fitting::subjects_of(trials);
  if (subjects.size() < 2)
    throw std::invalid_argument("cross-validation by subject needs two or more subjects, found " +
                                std::to_string(subjects.size()));
  std::vector<Fold> folds;
  for (const std::string& held_out : subjects) {
    std::vector<fitting::TrialData> train, test;
    for (const auto& t : trials) (t.subject == held_out ? test : train).push_back(t);
    folds.push_back({held_out, run_method(train, test, nullptr, options)});
  }
  return folds;
}

}  // namespace glovebridge::evaluation
