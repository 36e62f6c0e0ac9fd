// glovectl response: jitter of a still hand and delay on a movement, for a
// model (default: the compiled-in one), over poses from recordings.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "glovebridge/evaluation/response.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/model_file.hpp"

namespace glovebridge::glovectl {
namespace {

struct ResponseArgs {
  std::string data;
  std::string model;
  evaluation::ResponseOptions options;
  bool json = false;
};

void run(const ResponseArgs& a) {
  const model::ModelSpec spec =
      a.model.empty() ? model::default_model() : model::read_model_file(a.model);
  const auto trials = fitting::load_trials(a.data, {});
  const evaluation::Response r = evaluation::measure_response(spec, trials, a.options);
  nlohmann::ordered_json j;
  j["model"] = a.model.empty() ? "default (compiled in)" : a.model;
  j["rate_hz"] = a.options.rate_hz;
  j["noise_deg"] = a.options.noise_deg;
  j["jitter_rms_deg"] = r.jitter_rms_deg;
  j["jitter_rms_unsmoothed_deg"] = r.jitter_rms_unsmoothed_deg;
  j["step_frames_median"] = r.step_frames_median;
  j["step_frames_worst"] = r.step_frames_worst;
  j["step_frames_whole_median"] = r.step_frames_whole_median;
  j["step_frames_whole_worst"] = r.step_frames_whole_worst;
  j["movement_lag_frames"] = r.movement_lag_frames;
  j["movement_frames"] = r.frames;
  if (a.json)
    std::cout << j.dump() << "\n";
  else
    std::cout << j.dump(2) << "\n";
}

}  // namespace

void add_response_command(CLI::App& app) {
  auto args = std::make_shared<ResponseArgs>();
  CLI::App* cmd = app.add_subcommand(
      "response", "jitter of a still hand and delay on a movement (the smoothing's trade-off)");
  cmd->add_option("--data", args->data, "joint CSV file or folder: the poses and movements")
      ->required();
  cmd->add_option("--model", args->model, "model file (default: the compiled-in model)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--rate", args->options.rate_hz, "frame rate, Hz")
      ->check(CLI::Range(1.0, 10000.0))
      ->capture_default_str();
  cmd->add_option("--noise", args->options.noise_deg, "sensor noise on the still hand, degrees")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--seed", args->options.seed, "noise seed")->capture_default_str();
  cmd->add_flag("--json", args->json, "print one JSON line");
  cmd->callback([args] { run(*args); });
}

}  // namespace glovebridge::glovectl
