// glovectl record: poses from a recording or another program's JSON lines into
// the shared joint CSV format (plays back through glovebridge --play and feeds
// glovectl eval / fit), and optionally BVH for Blender and other animation tools.
//
//   glovectl record --from play rec.csv --out again.csv --motion grip
//   glovebridge --board boards/rpi4.board --view json | glovectl record --from json - --out me.csv
//   --bvh me.bvh
//
// Files are written atomically once the input ends (or Ctrl-C): an old file
// of that name is replaced only by a complete new one.
#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "glovebridge/files/atomic_file.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/model_file.hpp"
#include "pose_stream.hpp"
#include "recording_writer.hpp"

namespace glovebridge::glovectl {
namespace {

struct RecordArgs {
  PoseSourceArgs source;
  std::string out, bvh, model, motion = "recorded";
  std::string hand = "right";  // a two-glove stream: the hand recorded (one CSV is one hand)
  double rate = 75.0;
  long frames = 0;
};

int run_record(const RecordArgs& a) {
  const model::ModelSpec spec =
      a.model.empty() ? model::default_model() : model::read_model_file(a.model);
  const auto stream = open_pose_stream(pose_stream_options(a.source, false), spec);
  std::vector<RecordedFrame> frames;
  std::uint64_t t0 = 0;
  const core::Hand hand = a.hand == "left" ? core::Hand::left : core::Hand::right;
  std::uint64_t other_hand = 0;
  while (const auto p = stream->next()) {
    if (p->hand != hand) {
      ++other_hand;  // the other glove's poses of a two-glove bridge
      continue;
    }
    RecordedFrame f;
    if (frames.empty()) t0 = p->t_us;
    // Time from the poses' own stamps when they have them, else the rate.
    f.t = p->t_us >= t0 && t0 != 0 ? static_cast<double>(p->t_us - t0) / 1e6
                                   : static_cast<double>(frames.size()) / a.rate;
    f.angle_deg = p->angle_deg;
    frames.push_back(f);
    if (a.frames > 0 && static_cast<long>(frames.size()) >= a.frames) break;
  }
  // A reader stopped by --frames ends by a broken pipe: only one that ended by
  // itself says whether it failed.
  const bool stopped = a.frames > 0 && static_cast<long>(frames.size()) >= a.frames;
  if (const std::string why = stopped ? "" : stream->failure(); !why.empty()) {
    std::cerr << "glovectl record: " << why << ": nothing written\n";
    return kExitBadInput;
  }
  if (frames.empty()) {
    std::cerr << "glovectl record: no pose of the " << a.hand << " hand in the input"
              << (other_hand ? " (" + std::to_string(other_hand) + " of the other: --hand)" : "")
              << ": nothing written\n";
    return kExitBadInput;
  }
  if (other_hand)
    std::cerr << "glovectl record: " << other_hand << " poses of the other hand left out\n";
  files::write_file_atomically(a.out, joint_csv_text(frames, a.motion));
  if (!a.bvh.empty()) files::write_file_atomically(a.bvh, bvh_text(frames, a.rate));
  std::cerr << "glovectl record: " << frames.size() << " frames to " << a.out
            << (a.bvh.empty() ? "" : " and " + a.bvh) << "\n";
  return kExitOk;
}

}  // namespace

void add_record_command(CLI::App& app) {
  const auto [cmd, a] = add_command<RecordArgs>(
      app, "record",
      "Record poses into the joint CSV format (and BVH) from a recording or JSON lines",
      run_record);
  add_pose_source_options(cmd, a->source);
  cmd->add_option("--out", a->out, "joint CSV to write")->required();
  cmd->add_option("--bvh", a->bvh, "also write BVH motion here");
  cmd->add_option("--motion", a->motion, "the motion column's label (default: recorded)");
  cmd->add_option("--hand", a->hand,
                  "a two-glove stream: the hand to record (default right; the other's poses are "
                  "left out)")
      ->check(CLI::IsMember({"right", "left"}));
  cmd->add_option("--rate", a->rate,
                  "the glove's rate in Hz: BVH frame time, and times for poses without one")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--frames", a->frames, "stop after this many poses")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--model", a->model, "model file (for --from play)")->check(CLI::ExistingFile);
}

}  // namespace glovebridge::glovectl
