#include "hand_run.hpp"

#include <iostream>
#include <stdexcept>

#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/model_file.hpp"
#include "method_option.hpp"

namespace glovebridge::bridge {
namespace {

model::ModelSpec read_spec(const std::string& path) {
  return path.empty() ? model::default_model() : model::read_model_file(path);
}

model::ModelSpec read_first_spec(const std::string& path, const std::string& where) {
  try {
    return read_spec(path);
  } catch (const std::exception& e) {
    if (where.empty()) throw;
    throw std::runtime_error(where + ": " + e.what());
  }
}

}  // namespace

std::string model_path_for(const hal::Board& board, core::Hand hand, const ModelChoice& cli,
                           std::string* where) {
  if (where) where->clear();
  const bool left = hand == core::Hand::left;
  const std::string& own = left ? cli.left : cli.right;
  if (!own.empty()) return own;
  if (!cli.any.empty()) return cli.any;
  for (const char* key : {left ? "left_model" : "right_model", "model"}) {
    if (const hal::BoardEntry* e = board.setting_entry(key)) {
      const std::string path = *e->get(key);
      if (where) *where = e->where() + ": set " + key + "=" + path;
      return path;
    }
  }
  return "";
}

HandRun::HandRun(core::Hand hand, std::string model_path, std::string method, bool two_hands,
                 const std::string& where)
    : hand_(hand),
      model_path_(std::move(model_path)),
      method_(std::move(method)),
      label_(two_hands ? std::string(core::hand_name(hand)) + " hand: " : ""),
      stored_(read_first_spec(model_path_, where)),
      running_(stored_),
      reporter_(std::cerr, "glovebridge: " + label_) {
  apply_method(method_, running_);
  // SIGHUP: the file is read, parsed and compiled on the loader's thread;
  // the loop keeps making frames and installs the model when it is ready.
  loader_ = std::make_unique<ModelLoader>([path = model_path_, method = method_] {
    model::ModelSpec fresh = read_spec(path);
    model::ModelSpec running = fresh;
    apply_method(method, running);
    return std::make_pair(std::move(fresh), std::move(running));
  });
}

void HandRun::start(std::unique_ptr<hal::GloveSource> source) {
  pipe_ = std::make_unique<Pipeline>(std::move(source), running_, use_default(), hand_);
}

void HandRun::poll_reload(std::ostream& log) {
  auto loaded = loader_->poll();
  if (!loaded) return;
  if (loaded->compiled) {
    pipe_->install_model(std::move(loaded->compiled), loaded->running, use_default());
    stored_ = std::move(loaded->stored);
    running_ = std::move(loaded->running);
    log << "glovebridge: " << label_ << "model reloaded\n";
  } else {
    pipe_->count_model_refusal();
    log << "glovebridge: " << label_ << "new model refused, keeping the old: " << loaded->error
        << "\n";
  }
}

void HandRun::apply_calibration(const model::Calibration& cal,
                                const std::vector<model::MotionCapture>& motions,
                                std::ostream& log) {
  // A finished calibration replaces eq. 4's line and the captured motions'
  // trajectories; a model that does not compile with them is refused, and the
  // file is written only after that.
  model::ModelSpec fresh;
  try {
    fresh = model::with_user_motions(stored_, cal, motions);
  } catch (const std::invalid_argument& e) {
    log << "glovebridge: " << label_ << "calibration refused, keeping the old one: " << e.what()
        << "\n";
    return;
  }
  std::string what = "calibration";
  if (!motions.empty()) {
    what += " (eq. 4 and " + std::to_string(motions.size()) + " motions:";
    for (const auto& m : motions) what += " " + m.motion;
    what += ")";
  }
  model::ModelSpec running = fresh;
  apply_method(method_, running);
  const std::string why = pipe_->replace_model(running, false);
  if (!why.empty()) {
    log << "glovebridge: " << label_ << what << " refused, keeping the old one: " << why << "\n";
    return;
  }
  stored_ = fresh;
  running_ = running;
  if (model_path_.empty()) {
    log << "glovebridge: " << label_ << what
        << " applied (no model file to store it in: use --model or 'set model=')\n";
    return;
  }
  try {
    model::write_model_file(model_path_, stored_);
    log << "glovebridge: " << label_ << what << " applied and stored in " << model_path_ << "\n";
  } catch (const model::ModelFileError& e) {
    log << "glovebridge: " << label_ << what << " applied but not stored: " << e.what() << "\n";
  }
}

}  // namespace glovebridge::bridge
