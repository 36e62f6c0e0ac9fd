// glovectl eval: joint-angle error in degrees of a method against recordings,
// through the simulated 5-sensor glove and the fixed-point core (or the double
// reference), optionally leave-one-subject-out.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "fit_cli.hpp"
#include "glovebridge/evaluation/evaluate.hpp"
#include "glovebridge/evaluation/report.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/model_file.hpp"

namespace glovebridge::glovectl {
namespace {

struct EvalArgs {
  FitCli fit;  // how each fold's model is fitted when cross-validating
  std::string model;
  std::string train;  // `linear` without cross-validation: the data its map is fitted on
  // Cross-source: every model fitted on these sources together, tested on --data.
  std::vector<std::string> fit_data;
  std::string method = "default";
  std::string cross_validate;
  int calibration_trial = 0;
  bool tune = false;
  std::string tune_by;  // "" = rms
  bool reference = false;
  bool json = false;
  evaluation::EvalOptions eval;
};

void run(const EvalArgs& a) {
  const auto method = evaluation::parse_method(a.method);
  if (!method) throw std::invalid_argument("unknown method '" + a.method + "'");
  const auto trials = fitting::load_trials(a.fit.data, a.fit.labels());
  if (trials.empty()) throw std::invalid_argument(a.fit.data + ": no trials (after --motions)");

  evaluation::RunOptions run;
  run.method = *method;
  run.reference = a.reference;
  run.fit = a.fit.fit_options();
  run.eval = a.eval;
  run.eval.rate_hz = a.fit.rate_hz;
  run.natural = !a.fit.paper_model;
  run.natural_options = a.fit.natural_options(a.fit.rate_hz);
  run.calibration_trial = a.calibration_trial;
  run.tune = a.tune;
  run.tune_by = a.tune_by == "dominant" ? evaluation::RunOptions::TuneBy::dominant
                                        : evaluation::RunOptions::TuneBy::rms;
  if (!a.tune_by.empty() && !a.tune)
    throw std::invalid_argument("--tune-by needs --tune (it says what the tuning minimises)");
  if (a.tune && a.cross_validate.empty())
    throw std::invalid_argument("--tune needs --cross-validate (it tunes inside each fold)");
  if (a.calibration_trial > 0 && a.cross_validate != "subject")
    throw std::invalid_argument("--calibration-trial needs --cross-validate subject");

  if (!a.fit_data.empty() && (!a.cross_validate.empty() || !a.model.empty() || !a.train.empty()))
    throw std::invalid_argument(
        "--fit-data fits every model itself: it takes no --cross-validate, --model or --train");
  if (a.eval.user_range_seconds > 0 && a.fit_data.empty() && a.train.empty() &&
      a.cross_validate.empty())
    throw std::invalid_argument(
        "--user-range needs the population it calibrates onto: --fit-data, --train or "
        "--cross-validate");

  evaluation::Json report;
  if (!a.fit_data.empty()) {
    // Cross-source: fitted on other sources (their trials together) exactly
    // as `glovectl fit` would with the same options, scored on this one.
    std::vector<fitting::TrialData> train;
    std::string sources;
    for (const std::string& source : a.fit_data) {
      auto t = fitting::load_trials(source, a.fit.labels());
      if (t.empty()) throw std::invalid_argument(source + ": no trials (after --motions)");
      train.insert(train.end(), std::make_move_iterator(t.begin()),
                   std::make_move_iterator(t.end()));
      sources += (sources.empty() ? "" : " + ") + source;
    }
    report = evaluation::metrics_json(evaluation::run_method(train, trials, nullptr, run));
    report["protocol"] = "fitted on " + sources;
    if (a.fit_data.size() == 1)
      report["fit_data"] = a.fit_data.front();
    else
      report["fit_data"] = a.fit_data;
  } else if (!a.cross_validate.empty()) {
    if (!a.model.empty()) run.fit.calibration = model::read_model_file(a.model).calibration;
    if (a.cross_validate == "trial") {
      report = evaluation::folds_json(evaluation::cross_validate_trials(trials, run));
      report["protocol"] = "leave-one-trial-out within each subject";
    } else {
      report = evaluation::folds_json(evaluation::cross_validate_subjects(trials, run));
      report["protocol"] = "leave-one-subject-out";
    }
    report["calibration_trial"] = a.calibration_trial;
    report["tuned"] = a.tune;
    if (a.tune) report["tune_by"] = a.tune_by.empty() ? "rms" : a.tune_by;
    report["continuous"] = a.eval.continuous;
  } else {
    // Without --model: the model the bridge ships (compiled in), so that
    // `glovectl eval --method default --data D` scores what ships.
    model::ModelSpec spec;
    if (!a.model.empty())
      spec = model::read_model_file(a.model);
    else if (evaluation::needs_model(*method))
      spec = model::default_model();
    else
      spec.calibration = run.fit.calibration;
    std::vector<fitting::TrialData> train;
    if (a.eval.user_range_seconds > 0) train = fitting::load_trials(a.train, a.fit.labels());
    if (*method == evaluation::EvalMethod::linear) {
      if (a.train.empty()) {
        train = trials;
      } else {
        train = fitting::load_trials(a.train, a.fit.labels());
      }
    }
    report = evaluation::metrics_json(evaluation::run_method(train, trials, &spec, run));
    report["protocol"] =
        a.model.empty() && evaluation::needs_model(*method) ? "shipped model" : "model";
    if (*method == evaluation::EvalMethod::linear) report["linear_in_sample"] = a.train.empty();
  }
  report["method"] = evaluation::method_name(*method);
  report["engine"] = *method == evaluation::EvalMethod::linear ? "host-double"
                     : a.reference                             ? "reference"
                                                               : "core";
  report["user_range_seconds"] = a.eval.user_range_seconds;
  report["user_range_gain"] = a.eval.user_range_gain;
  report["noise_deg"] = a.eval.noise_deg;
  report["gain_error"] = a.eval.gain_error;
  report["offset_error_deg"] = a.eval.offset_error_deg;
  report["rate_hz"] = a.fit.rate_hz;
  report["data"] = a.fit.data;
  if (a.json) {
    std::cout << report.dump() << "\n";
  } else {
    std::cout << "method " << report["method"].get<std::string>() << " ("
              << report["engine"].get<std::string>() << "), "
              << report["protocol"].get<std::string>() << ", noise " << a.eval.noise_deg << " deg\n"
              << evaluation::metrics_text(report);
  }
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand("eval", "joint-angle error in degrees against recordings");
  args->fit.add_to(*cmd);
  cmd->add_option("--model", args->model,
                  "model file to evaluate (default: the shipped model, compiled in; with "
                  "--cross-validate: only its calibration is used)")
      ->check(CLI::ExistingFile);
  std::string methods;
  for (const auto& m : evaluation::method_names()) methods += (methods.empty() ? "" : ", ") + m;
  cmd->add_option("--method", args->method, "one of: " + methods)
      ->check(CLI::IsMember(evaluation::method_names()))
      ->capture_default_str();
  cmd->add_option("--cross-validate", args->cross_validate,
                  "subject: fit on all subjects but one, test on it, for every subject; trial: "
                  "personal models, for each subject fit on its other trials, test on one")
      ->check(CLI::IsMember({"subject", "trial"}));
  cmd->add_option("--calibration-trial", args->calibration_trial,
                  "with --cross-validate subject: the held-out subject's trials of this number "
                  "are its user calibration (sensor readings only, for the natural method's "
                  "trajectories); every method is scored on its other trials")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--tune", args->tune,
                "nested cross-validation: choose the natural method's mix width, stay and "
                "per-motion pull inside each fold, from its training data only");
  cmd->add_option("--tune-by", args->tune_by,
                  "what --tune minimises: rms (the inner RMS) or dominant (the inner share of "
                  "late frames naming the wrong motion, ties by RMS); default rms")
      ->check(CLI::IsMember({"rms", "dominant"}));
  cmd->add_flag("--continuous", args->eval.continuous,
                "play each subject's trials back to back without resetting the estimator "
                "(ordered by trial number, then file: the grasps alternate), as in a session");
  cmd->add_option(
      "--train", args->train,
      "linear without --cross-validate: fit its map on this data (default: the test data, "
      "reported as in-sample)");
  cmd->add_option("--fit-data", args->fit_data,
                  "cross-source: fit the method's model on this joint CSV or BVH file or "
                  "folder (as `glovectl fit` with the same options would) and score it on "
                  "--data; repeatable: fitted on every source given together");
  cmd->add_option("--user-range", args->eval.user_range_seconds,
                  "a user range calibration: each person's first trial, its first this many "
                  "seconds of sensor readings (never its joints), sets a gain and offset per "
                  "finger onto the training population's 5th/95th percentiles of S over the "
                  "same window; every frame is scored (needs --fit-data, --train or "
                  "--cross-validate)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--user-range-gain", args->eval.user_range_gain,
                "with --user-range: also a gain per finger matching the 5th-95th percentile span "
                "(default: an offset only, the open hand onto the population's)");
  cmd->add_option("--noise", args->eval.noise_deg, "Gaussian sensor noise, degrees (SD)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--gain-error", args->eval.gain_error,
                  "SD of a per-trial, per-finger relative gain error (0.05 = 5 %)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--offset-error", args->eval.offset_error_deg,
                  "SD of a per-trial, per-finger offset error, degrees")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", args->eval.seed, "noise seed")->capture_default_str();
  cmd->add_flag("--reference", args->reference,
                "run the double reference instead of the fixed-point core");
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([args] { run(*args); });
}

}  // namespace glovebridge::glovectl
