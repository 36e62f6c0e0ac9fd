#pragma once
// One hand of the bridge: its glove's pipeline, its model file (each hand has
// its own model and calibration), its SIGHUP loader and its stderr reporter.
// A one-glove board has one; a two-glove board (docs/BOARD_FILES.md) two,
// which share the sinks.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/board.hpp"
#include "glovebridge/model/model_spec.hpp"
#include "glovebridge/model/user_motions.hpp"
#include "model_loader.hpp"
#include "pipeline.hpp"
#include "source_reporter.hpp"

namespace glovebridge::bridge {

// Where a hand's model comes from: the command line's --left-model /
// --right-model, else its --model, else the board's `set left_model=` /
// `right_model=`, else its `set model=`; empty: the compiled-in model.
struct ModelChoice {
  std::string any;    // --model
  std::string left;   // --left-model
  std::string right;  // --right-model
};
// `where`, when given, is set to "FILE:LINE: set KEY=PATH" when the path is the
// board's (so a model that fails to load names the board line), "" otherwise.
std::string model_path_for(const hal::Board& board, core::Hand hand, const ModelChoice& cli,
                           std::string* where = nullptr);

class HandRun {
 public:
  // Reads the model (the file, or the compiled-in one when `model_path` is
  // empty) and applies --method; throws on a bad file, its message prefixed
  // with `where` (model_path_for's board line) when that is given.
  HandRun(core::Hand hand, std::string model_path, std::string method, bool two_hands,
          const std::string& where = "");

  // The pipeline, once the source is known (make_source needs the spec).
  void start(std::unique_ptr<hal::GloveSource> source);

  core::Hand hand() const { return hand_; }
  Pipeline& pipe() { return *pipe_; }
  const Pipeline& pipe() const { return *pipe_; }
  const model::ModelSpec& running() const { return running_; }
  const std::string& model_path() const { return model_path_; }
  bool use_default() const { return model_path_.empty(); }
  // "" on a one-glove board, "left hand: " on a two-glove one, for messages.
  const std::string& label() const { return label_; }

  void request_reload() { loader_->request(); }
  // Installs (or refuses, with a message) a model the loader has finished.
  void poll_reload(std::ostream& log);
  // A finished calibration (eq. 4's line and, when the flow captured them,
  // the user's own motion trajectories: model::with_user_motions): applied if
  // the model compiles with it, then stored in the hand's model file. A
  // refused one changes nothing, in memory or on disk.
  void apply_calibration(const model::Calibration& cal,
                         const std::vector<model::MotionCapture>& motions, std::ostream& log);
  void after_turn() { reporter_.after_turn(pipe_->source(), pipe_->turn_frame() != nullptr); }

  bool ended = false;  // the source had nothing more (a recording)

 private:
  core::Hand hand_;
  std::string model_path_, method_, label_;
  model::ModelSpec stored_;   // as the file has it
  model::ModelSpec running_;  // what runs (--method applied)
  std::unique_ptr<Pipeline> pipe_;
  std::unique_ptr<ModelLoader> loader_;
  SourceReporter reporter_;
};

}  // namespace glovebridge::bridge
