// Folds: one method fitted on a fold's training data and scored on its test
// trials (run_method), over leave-one-subject-out or leave-one-trial-out.
#include <stdexcept>
#include <tuple>

#include "glovebridge/evaluation/evaluate.hpp"
#include "splits.hpp"
#include "tuning.hpp"

namespace glovebridge::evaluation {
namespace {

void require_subjects(const std::vector<fitting::TrialData>& trials) {
  for (const auto& t : trials)
    if (t.subject.empty())
      throw std::invalid_argument(t.origin +
                                  ": no subject (name files S<k>_... or add a `subject` column)");
}

}  // namespace

using detail::motion_names;
using detail::split_subject;
using detail::trial_numbers;

Metrics run_method(const Training& train, const std::vector<fitting::TrialData>& test,
                   const model::ModelSpec* given, const RunOptions& options_in) {
  RunOptions options = options_in;
  std::string tuned_note;
  if (options.tune && !given && options.method == EvalMethod::default_model && options.natural)
    std::tie(options.natural_options, tuned_note) = detail::tune_natural(train, options);
  const std::vector<fitting::TrialData>& own =
      train.personal.empty() ? train.population : train.personal;
  model::ModelSpec fitted;
  if (given) {
    fitted = *given;
  } else if (options.method == EvalMethod::default_model && options.natural) {
    fitted = fitting::fit_natural(train.population, train.personal,
                                  fitting::sensor_recordings(train.calibration), options.fit,
                                  options.natural_options);
  } else if (needs_model(options.method)) {
    fitted = fitting::fit_model(own, options.fit);
  } else {
    fitted.calibration = options.fit.calibration;
  }
  if (options.eval.user_range_seconds > 0 && own.empty())
    throw std::invalid_argument(
        "a user range calibration needs training recordings (the population's span)");
  if (options.eval.user_range_seconds > 0)
    options.eval.range_target =
        population_span(own, options.eval.user_range_seconds, options.eval.rate_hz);
  std::unique_ptr<FrameEstimator> est;
  if (options.method == EvalMethod::linear) {
    est = make_linear_estimator(fitting::fit_linear(own, options.fit.rate_hz), fitted.calibration);
  } else {
    const model::ModelSpec spec = spec_for(options.method, fitted);
    est = options.reference ? make_reference_estimator(spec) : make_core_estimator(spec);
  }
  Metrics m = evaluate(test, *est, fitted.calibration, motion_names(fitted), options.eval);
  m.tuned = tuned_note;
  return m;
}

Metrics run_method(const std::vector<fitting::TrialData>& train,
                   const std::vector<fitting::TrialData>& test, const model::ModelSpec* given,
                   const RunOptions& options) {
  Training t;
  t.population = train;
  return run_method(t, test, given, options);
}

std::vector<Fold> cross_validate_subjects(const std::vector<fitting::TrialData>& trials,
                                          const RunOptions& options) {
  require_subjects(trials);
  const std::vector<std::string> subjects = fitting::subjects_of(trials);
  if (subjects.size() < 2)
    throw std::invalid_argument("cross-validation by subject needs two or more subjects, found " +
                                std::to_string(subjects.size()));
  std::vector<Fold> folds;
  for (const std::string& held_out : subjects) {
    Training train;
    std::vector<fitting::TrialData> test;
    split_subject(trials, held_out, options.calibration_trial, train, test);
    if (options.calibration_trial > 0 && train.calibration.empty())
      throw std::invalid_argument("subject " + held_out + " has no trial " +
                                  std::to_string(options.calibration_trial) +
                                  " for --calibration-trial");
    if (test.empty())
      throw std::invalid_argument("subject " + held_out + " has no trial left to score");
    folds.push_back({held_out, run_method(train, test, nullptr, options)});
  }
  return folds;
}

std::vector<Fold> cross_validate_trials(const std::vector<fitting::TrialData>& trials,
                                        const RunOptions& options) {
  require_subjects(trials);
  std::vector<Fold> folds;
  for (const std::string& subject : fitting::subjects_of(trials)) {
    std::vector<fitting::TrialData> own;
    for (const auto& t : trials)
      if (t.subject == subject) own.push_back(t);
    const std::vector<int> numbers = trial_numbers(own);
    if (numbers.size() < 2)
      throw std::invalid_argument("subject " + subject +
                                  ": leave-one-trial-out needs two or more trial numbers");
    for (int held_out : numbers) {
      Training train;
      std::vector<fitting::TrialData> test;
      for (const auto& t : trials) {
        if (t.subject != subject)
          train.population.push_back(t);
        else
          (t.number == held_out ? test : train.personal).push_back(t);
      }
      folds.push_back(
          {subject + "/" + std::to_string(held_out), run_method(train, test, nullptr, options)});
    }
  }
  return folds;
}

}  // namespace glovebridge::evaluation
