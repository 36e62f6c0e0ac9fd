// glovectl convert: one recording as the joint CSV format, the angles exactly
// as fit and eval read them (a hand BVH's flexions, docs/FITTING.md), so they
// can be checked, plotted or compared with another conversion.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "glovebridge/files/atomic_file.hpp"
#include "glovebridge/fitting/dataset.hpp"
#include "recording_writer.hpp"

namespace glovebridge::glovectl {
namespace {

struct ConvertArgs {
  std::string data, out, motion = "recorded";
};

int run_convert(const ConvertArgs& a) {
  const auto trials = fitting::load_trials(a.data, {});
  if (trials.size() != 1)
    throw std::invalid_argument(a.data + ": " + std::to_string(trials.size()) +
                                " trials; convert takes one recording of one trial");
  const fitting::TrialData& trial = trials.front();
  std::vector<RecordedFrame> frames(trial.t.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    frames[k].t = trial.t[k] - trial.t.front();
    for (int j = 0; j < hal::kJoints; ++j)
      frames[k].angle_deg[j] = static_cast<float>(trial.joints[k][j]);
  }
  files::write_file_atomically(
      a.out, joint_csv_text(frames, trial.motion.empty() ? a.motion : trial.motion));
  std::cerr << "glovectl convert: " << frames.size() << " frames to " << a.out << "\n";
  return kExitOk;
}

}  // namespace

void add_convert_command(CLI::App& app) {
  const auto [cmd, a] = add_command<ConvertArgs>(
      app, "convert",
      "write one joint CSV or hand BVH recording as joint CSV (as fit and eval read it)",
      run_convert);
  cmd->add_option("data", a->data, "joint CSV or BVH file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "joint CSV to write (atomically)")->required();
  cmd->add_option("--motion", a->motion,
                  "the motion column's label where the input has none (default: recorded)");
}

}  // namespace glovebridge::glovectl
