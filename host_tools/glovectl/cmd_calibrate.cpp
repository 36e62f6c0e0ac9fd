// glovectl calibrate: eq. 4 per finger from raw readings at known MCP angles,
// written into a model file atomically.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "glovebridge/fitting/calibration.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/eq4_fit.hpp"
#include "glovebridge/model/model_file.hpp"

namespace glovebridge::glovectl {
namespace {

struct CalibrateArgs {
  std::string readings;
  std::string model;
  std::string out;
  bool json = false;
  double warn_residual_deg = model::kWarnResidualDeg;
};

void run(const CalibrateArgs& a) {
  if (a.model.empty() && a.out.empty())
    throw std::invalid_argument("give --model (updated in place) or --out");
  const auto readings = fitting::read_calibration_readings(a.readings);
  const fitting::CalibrationFit fit = fitting::fit_calibration(readings);
  model::ModelSpec spec =
      a.model.empty() ? model::default_model() : model::read_model_file(a.model);
  spec.calibration = fit.calibration;
  if (const std::string problem = model::validate(spec); !problem.empty())
    throw std::invalid_argument("calibrated model is not valid: " + problem);
  const std::string out = a.out.empty() ? a.model : a.out;
  model::write_model_file(out, spec);

  if (a.json) {
    nlohmann::json j;
    j["out"] = out;
    j["readings"] = readings.size();
    j["angles_deg"] = fit.angles;
    for (int f = 0; f < model::kFingers; ++f) {
      const auto fi = static_cast<std::size_t>(f);
      j["fingers"][model::kFingerNames[fi]] = {{"gain_deg_per_count", fit.calibration.gain[fi]},
                                               {"offset_deg", fit.calibration.offset[fi]},
                                               {"residual_rms_deg", fit.residual_rms_deg[fi]}};
    }
    std::cout << j.dump() << "\n";
  } else {
    std::printf("%-8s %12s %10s %10s\n", "finger", "gain deg/ct", "offset", "resid RMS");
    for (int f = 0; f < model::kFingers; ++f) {
      const auto fi = static_cast<std::size_t>(f);
      std::printf("%-8s %12.6f %10.3f %10.3f\n", model::kFingerNames[fi], fit.calibration.gain[fi],
                  fit.calibration.offset[fi], fit.residual_rms_deg[fi]);
    }
    std::printf("wrote %s (%zu readings at %zu angles)\n", out.c_str(), readings.size(),
                fit.angles.size());
  }
  for (int f = 0; f < model::kFingers; ++f)
    if (fit.residual_rms_deg[static_cast<std::size_t>(f)] > a.warn_residual_deg)
      std::cerr << "glovectl: warning: finger " << model::kFingerNames[static_cast<std::size_t>(f)]
                << " is " << fit.residual_rms_deg[static_cast<std::size_t>(f)]
                << " deg RMS off a straight line: check the sensor and the poses\n";
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "eq. 4 per finger from raw readings at MCP 0/30/60/90 deg, into a model file");
  cmd->add_option("--readings", args->readings,
                  "CSV: header with mcp_deg,thumb,index,middle,ring,little; one reading per row")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--model", args->model, "model file to update (in place unless --out)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "write here instead (from --model, or the built-in default)");
  cmd->add_option("--warn-residual", args->warn_residual_deg,
                  "warn when a finger is this far (RMS deg) off a straight line")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([args] { run(*args); });
}

}  // namespace glovebridge::glovectl
