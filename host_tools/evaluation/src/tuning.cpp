// Tuning: the natural method's filter and pull chosen on inner folds.
#include "tuning.hpp"

#include <cstdio>
#include <limits>
#include <map>

#include "splits.hpp"

namespace glovebridge::evaluation {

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

namespace detail {
namespace {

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

}  // namespace

// Candidates differ in the per-motion pull (a refit) and the mix (the same fitted maps),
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

}  // namespace detail
}  // namespace glovebridge::evaluation
