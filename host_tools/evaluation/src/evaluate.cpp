#include "glovebridge/evaluation/evaluate.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <tuple>
#include <utility>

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

// The estimator's ratio slots grouped by key motion (model::key_motion): the
// key motions sorted by name, and each slot's index among them. Built once per
// evaluation, so the per-frame vote below allocates nothing.
struct KeyMotions {
  std::vector<std::string> names;
  std::vector<std::size_t> of_slot;

  explicit KeyMotions(const std::vector<std::string>& motion_names) {
    // Only the first kMaxRatios slots can carry a ratio (so at most that many keys).
    const std::size_t slots = std::min(motion_names.size(), static_cast<std::size_t>(kMaxRatios));
    for (std::size_t k = 0; k < slots; ++k) names.push_back(model::key_motion(motion_names[k]));
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    for (std::size_t k = 0; k < slots; ++k)
      of_slot.push_back(static_cast<std::size_t>(
          std::lower_bound(names.begin(), names.end(), model::key_motion(motion_names[k])) -
          names.begin()));
  }

  // The key motion with the largest share of the mix, a share being the sum
  // of its variants' ratios (the first by name on a tie); "" without slots.
  std::string dominant(const Prediction& p) const {
    std::array<double, kMaxRatios> share{};
    std::array<bool, kMaxRatios> seen{};  // keys with a slot this frame
    for (int i = 0; i < p.motion_count && i < kMaxRatios; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (k >= of_slot.size()) continue;
      share[of_slot[k]] += p.ratio[k];
      seen[of_slot[k]] = true;
    }
    const std::string* best = nullptr;
    double most = -1;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (seen[k] && share[k] > most) {
        most = share[k];
        best = &names[k];
      }
    return best ? *best : std::string();
  }
};

// A session's order: by subject, then trial number, then file; within that,
// each next trial is the first one left whose key motion differs from the one
// just played (the two harness objects of one number are not played back to
// back), so consecutive grasps differ wherever they can.
std::vector<const fitting::TrialData*> session_order(std::vector<const fitting::TrialData*> left) {
  std::stable_sort(left.begin(), left.end(), [](const auto* a, const auto* b) {
    return std::tie(a->subject, a->number, a->origin) < std::tie(b->subject, b->number, b->origin);
  });
  std::vector<const fitting::TrialData*> out;
  while (!left.empty()) {
    auto next = left.begin();
    if (!out.empty()) {
      const fitting::TrialData& last = *out.back();
      for (auto it = left.begin(); it != left.end(); ++it) {
        if ((*it)->subject != left.front()->subject || (*it)->number != left.front()->number) break;
        if (model::key_motion((*it)->motion) != model::key_motion(last.motion)) {
          next = it;
          break;
        }
      }
    }
    out.push_back(*next);
    left.erase(next);
  }
  return out;
}

}  // namespace

Metrics evaluate(const std::vector<fitting::TrialData>& trials, FrameEstimator& estimator,
                 const model::Calibration& cal, const std::vector<std::string>& motion_names,
                 const EvalOptions& options) {
  Metrics m;
  const KeyMotions keys(motion_names);
  std::vector<const fitting::TrialData*> order;
  for (const fitting::TrialData& t : trials) order.push_back(&t);
  if (options.continuous) order = session_order(order);
  const std::string* session = nullptr;  // the subject whose session is playing
  const std::map<std::string, SensorCorrection> corrections =
      options.user_range_seconds > 0
          ? user_corrections(trials, options.range_target, options.user_range_seconds,
                             options.rate_hz, options.user_range_gain)
          : std::map<std::string, SensorCorrection>{};
  for (const fitting::TrialData* raw_ptr : order) {
    const fitting::TrialData& raw = *raw_ptr;
    const std::string label = model::key_motion(raw.motion);
    const fitting::TrialData trial = fitting::resample_uniform(raw, options.rate_hz);
    std::mt19937_64 rng(trial_seed(options.seed, raw));
    sim::SensorNoise noise;
    noise.sigma_deg = options.noise_deg;
    std::normal_distribution<double> unit(0.0, 1.0);
    for (int f = 0; f < model::kFingers; ++f) {
      noise.gain_error[static_cast<std::size_t>(f)] = options.gain_error * unit(rng);
      noise.offset_error[static_cast<std::size_t>(f)] = options.offset_error_deg * unit(rng);
    }
    if (!options.continuous || session == nullptr || *session != raw.subject) estimator.reset();
    session = &raw.subject;
    const auto own_range = corrections.find(person_of(raw));
    const double t0 = trial.t.front();
    const double duration = trial.t.back() - t0;
    const std::size_t n = trial.t.size();
    Prediction p;
    for (std::size_t k = 0; k < n; ++k) {
      sim::SensorVector s = sim::sensors_from_joints(trial.joints[k]);
      if (options.noise_deg > 0 || options.gain_error > 0 || options.offset_error_deg > 0)
        s = sim::apply_noise(s, noise, rng);
      if (own_range != corrections.end())
        for (std::size_t f = 0; f < s.size(); ++f)
          s[f] = own_range->second.gain[f] * s[f] + own_range->second.offset[f];
      estimator.step(sim::counts_from_sensors(cal, s), p);
      m.add_frame(trial.joints[k], p.angle, label);
      if (p.motion_count > 0) m.has_ratios = true;
      // Second half by normalised time (by row when the trial has no duration).
      const double u = duration > 0 ? (trial.t[k] - t0) / duration
                                    : static_cast<double>(k) /
                                          static_cast<double>(std::max<std::size_t>(n - 1, 1));
      if (p.motion_count > 0 && !label.empty() && u >= 0.5) {
        const bool hit = keys.dominant(p) == label;
        m.dominant.frames += 1;
        m.dominant.hits += hit ? 1 : 0;
        HitCount& h = m.dominant_by_motion[label];
        h.frames += 1;
        h.hits += hit ? 1 : 0;
      }
    }
  }
  return m;
}

std::vector<fitting::NaturalOptions> default_tune_grid(const fitting::NaturalOptions& base) {
  std::vector<fitting::NaturalOptions> grid;
  for (double sigma : {25.0, 50.0, 100.0, 200.0, 400.0})
    for (double stay : {0.99, 0.999, 0.9999})
      for (double lambda : {0.01, 0.1}) {
        fitting::NaturalOptions o = base;
        o.mix.sigma_deg = o.personal_mix.sigma_deg = sigma;
        o.mix.stay = o.personal_mix.stay = stay;
        o.lambda_motion = lambda;
        grid.push_back(o);
      }
  return grid;
}

namespace {

void require_subjects(const std::vector<fitting::TrialData>& trials) {
  for (const auto& t : trials)
    if (t.subject.empty())
      throw std::invalid_argument(t.origin +
                                  ": no subject (name files S<k>_... or add a `subject` column)");
}

// Leave `held_out` out: the others train, its trial `calibration_trial` (when
// > 0) is its user calibration, the rest of its trials are scored.
void split_subject(const std::vector<fitting::TrialData>& trials, const std::string& held_out,
                   int calibration_trial, Training& train, std::vector<fitting::TrialData>& test) {
  for (const auto& t : trials) {
    if (t.subject != held_out)
      train.population.push_back(t);
    else if (calibration_trial > 0 && t.number == calibration_trial)
      train.calibration.push_back(t);
    else
      test.push_back(t);
  }
}

std::vector<int> trial_numbers(const std::vector<fitting::TrialData>& trials) {
  std::vector<int> numbers;
  for (const auto& t : trials) numbers.push_back(t.number);
  std::sort(numbers.begin(), numbers.end());
  numbers.erase(std::unique(numbers.begin(), numbers.end()), numbers.end());
  return numbers;
}

// The inner folds of a fold's training data: leave one of the user's trial
// numbers out when there are personal recordings, else leave one population
// subject out (with its calibration trial, as the outer protocol has it).
std::vector<std::pair<Training, std::vector<fitting::TrialData>>> inner_folds(
    const Training& train, int calibration_trial) {
  std::vector<std::pair<Training, std::vector<fitting::TrialData>>> folds;
  if (!train.personal.empty()) {
    const std::vector<int> numbers = trial_numbers(train.personal);
    if (numbers.size() < 2) return folds;
    for (int k : numbers) {
      Training in;
      in.population = train.population;
      std::vector<fitting::TrialData> test;
      for (const auto& t : train.personal) (t.number == k ? test : in.personal).push_back(t);
      folds.emplace_back(std::move(in), std::move(test));
    }
    return folds;
  }
  for (const std::string& held_out : fitting::subjects_of(train.population)) {
    Training in;
    std::vector<fitting::TrialData> test;
    split_subject(train.population, held_out, calibration_trial, in, test);
    if (!test.empty()) folds.emplace_back(std::move(in), std::move(test));
  }
  return folds;
}

std::vector<std::string> motion_names(const model::ModelSpec& spec) {
  std::vector<std::string> names;
  for (const auto& motion : spec.motions) names.push_back(motion.name);
  return names;
}

// Nested cross-validation: every candidate of the grid scored on the inner
// folds of `train` (mean RMS, or mean share of wrong-motion frames then RMS:
// RunOptions::tune_by); returns the best and a note of the choice. Candidates
// differ in the per-motion pull (a refit) and the mix (the same fitted maps),
// so each inner fold is fitted once per pull.
std::pair<fitting::NaturalOptions, std::string> tune_natural(const Training& train,
                                                             const RunOptions& options) {
  const auto folds = inner_folds(train, options.calibration_trial);
  if (folds.empty()) return {options.natural_options, "not tuned: no inner folds (defaults kept)"};
  const auto grid =
      options.tune_grid.empty() ? default_tune_grid(options.natural_options) : options.tune_grid;
  std::vector<double> sum(grid.size(), 0.0);
  std::vector<double> missed(grid.size(), 0.0);  // 1 - dominant share
  for (const auto& [in_train, in_test] : folds) {
    const auto calibration = fitting::sensor_recordings(in_train.calibration);
    std::map<double, model::ModelSpec> by_pull;
    for (std::size_t g = 0; g < grid.size(); ++g) {
      auto it = by_pull.find(grid[g].lambda_motion);
      if (it == by_pull.end())
        it = by_pull
                 .emplace(grid[g].lambda_motion,
                          fitting::fit_natural(in_train.population, in_train.personal, calibration,
                                               options.fit, grid[g]))
                 .first;
      model::ModelSpec spec = it->second;
      spec.mix = grid[g].mix_for(!in_train.personal.empty());
      spec.smooth = grid[g].smooth;
      auto est = make_core_estimator(spec);
      const Metrics m = evaluate(in_test, *est, spec.calibration, motion_names(spec), options.eval);
      sum[g] += m.overall.rms();
      missed[g] += m.dominant.frames > 0 ? 1.0 - m.dominant.share() : 0.0;
    }
  }
  const double n = static_cast<double>(folds.size());
  const bool by_rms = options.tune_by == RunOptions::TuneBy::rms;
  fitting::NaturalOptions chosen = options.natural_options;
  std::pair<double, double> best{std::numeric_limits<double>::infinity(), 0.0};
  double best_rms = 0, best_missed = 0;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const double rms = sum[g] / n, miss = missed[g] / n;
    const std::pair<double, double> score = by_rms ? std::pair{rms, 0.0} : std::pair{miss, rms};
    if (score < best) {
      best = score;
      best_rms = rms;
      best_missed = miss;
      chosen = grid[g];
    }
  }
  const model::MixFilter& mix = chosen.mix_for(!train.personal.empty());
  char note[200];
  std::snprintf(note, sizeof note,
                "mix-sigma %g mix-stay %g lambda-motion %g (inner RMS %.3f, dominant %.1f %%)",
                mix.sigma_deg, mix.stay, chosen.lambda_motion, best_rms,
                100.0 * (1.0 - best_missed));
  return {chosen, note};
}

}  // namespace

Metrics run_method(const Training& train, const std::vector<fitting::TrialData>& test,
                   const model::ModelSpec* given, const RunOptions& options_in) {
  RunOptions options = options_in;
  std::string tuned_note;
  if (options.tune && !given && options.method == EvalMethod::default_model && options.natural)
    std::tie(options.natural_options, tuned_note) = tune_natural(train, options);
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
