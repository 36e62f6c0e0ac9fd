// glovectl fit: a model file from joint recordings (METHOD.md 3.2-3.3, eqs. 1-3).
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "fit_cli.hpp"
#include "glovebridge/fitting/fit.hpp"
#include "glovebridge/fitting/natural_fit.hpp"
#include "glovebridge/fitting/sensor_recording.hpp"
#include "glovebridge/model/model_file.hpp"

namespace glovebridge::glovectl {
namespace {

struct FitArgs {
  FitCli fit;
  std::string out;
  std::string personal;               // the user's own joint recordings: a personal model
  std::string calibration;            // the user's own recordings, sensor readings only
  std::vector<std::string> captures;  // MOTION=FILE: `glovectl capture` of a real glove
  std::string name;                   // "": name_of_data(--data)
  bool json = false;
};

// "west-hogan-r2g" for ../shared/data/west-hogan-r2g/ (or a file's stem): a
// model is named after its data unless --name says otherwise.
std::string name_of_data(const std::string& data) {
  std::filesystem::path p = std::filesystem::path(data).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  if (p.filename() == "." || p.filename() == ".." || p.empty())
    p = std::filesystem::weakly_canonical(p);
  return p.stem().string();
}

void run(const FitArgs& a) {
  const std::vector<fitting::TrialData> trials = fitting::load_trials(a.fit.data, a.fit.labels());
  fitting::FitOptions options = a.fit.fit_options();
  options.name = a.name.empty() ? name_of_data(a.fit.data) : a.name;
  const auto subjects = fitting::subjects_of(trials);
  // What the file's numbers depend on, and nothing else (no date, no output
  // path): the same command on the same data writes the same bytes.
  options.provenance = "glovectl fit " + a.fit.arguments() + " --name " + options.name + "; " +
                       std::to_string(trials.size()) + " trials, " +
                       std::to_string(subjects.size()) + " subjects";
  if (!a.personal.empty()) options.provenance += "; personal: " + a.personal;
  if (!a.calibration.empty()) options.provenance += "; user calibration: " + a.calibration;
  std::vector<fitting::TrialData> personal;
  std::vector<fitting::SensorRecording> calibration;
  if (!a.personal.empty()) personal = fitting::load_trials(a.personal, a.fit.labels());
  if (!a.calibration.empty())
    calibration = fitting::sensor_recordings(fitting::load_trials(a.calibration, a.fit.labels()));
  for (const std::string& c : a.captures) {
    const auto eq = c.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == c.size())
      throw std::invalid_argument("--calibration-capture '" + c + "': expected MOTION=FILE");
    calibration.push_back(
        fitting::read_capture(c.substr(eq + 1), c.substr(0, eq), options.calibration));
    options.provenance += "; capture " + c;
  }
  if (a.fit.paper_model && (!personal.empty() || !calibration.empty()))
    throw std::invalid_argument(
        "--personal, --calibration-data and --calibration-capture need the natural method");
  const model::ModelSpec spec =
      a.fit.paper_model
          ? fitting::fit_model(trials, options)
          : fitting::fit_natural(trials, personal, calibration, options, a.fit.natural_options(0));
  model::write_model_file(a.out, spec);
  if (a.json) {
    nlohmann::json j;
    j["out"] = a.out;
    j["trials"] = trials.size();
    j["subjects"] = subjects;
    nlohmann::json motions = nlohmann::json::object();
    for (const auto& name : fitting::motions_of(trials)) {
      int n = 0;
      for (const auto& t : trials) n += t.motion == name ? 1 : 0;
      motions[name] = n;
    }
    j["motions"] = motions;
    j["points"] = options.points;
    j["provenance"] = spec.provenance;
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "wrote " << a.out << ": " << spec.motions.size() << " motions from "
              << trials.size() << " trials\n";
  }
}

}  // namespace

void add_fit_command(CLI::App& app) {
  auto args = std::make_shared<FitArgs>();
  CLI::App* cmd = app.add_subcommand("fit", "fit a model file from joint recordings");
  args->fit.add_to(*cmd);
  cmd->add_option("--out", args->out, "model file to write (atomically)")->required();
  cmd->add_option("--name", args->name,
                  "the model's name (default: the --data folder's or file's)");
  cmd->add_option("--personal", args->personal,
                  "the user's own joint recordings (CSV or folder): a personal model, fitted on "
                  "them with --data as its prior")
      ->check(CLI::ExistingPath);
  cmd->add_option("--calibration-data", args->calibration,
                  "the user's own recording of the key motions: only its sensor readings and "
                  "labels are used, for the motion trajectories")
      ->check(CLI::ExistingPath);
  cmd->add_option("--calibration-capture", args->captures,
                  "MOTION=FILE, repeatable: a user calibration from the real glove, one "
                  "`glovectl capture` of each key motion (counts through eq. 4 of "
                  "--calibration-from)");
  cmd->add_flag("--json", args->json, "print a JSON summary");
  cmd->callback([args] { run(*args); });
}

}  // namespace glovebridge::glovectl
