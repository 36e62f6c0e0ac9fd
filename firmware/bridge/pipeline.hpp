#pragma once
// The one path for data: source -> normalise -> estimate -> sinks. The model
// can be replaced while running (SIGHUP); a model that fails to load or
// compile is refused and the one in use stays. A pipeline is one hand's: a
// two-glove bridge runs two, which share their sinks (each pose says its hand).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/core/gestures.hpp"
#include "glovebridge/hal/glove_source.hpp"
#include "glovebridge/hal/pose_sink.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::bridge {

struct PipelineStats {
  std::uint64_t poses = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t losses = 0;
  std::uint64_t model_reloads = 0;
  std::uint64_t model_refusals = 0;
};

class Pipeline {
 public:
  // Throws std::runtime_error if `spec` does not compile.
  Pipeline(std::unique_ptr<hal::GloveSource> source, const model::ModelSpec& spec,
           bool default_model, core::Hand hand = core::Hand::right);

  // A sink may be shared with the other hand's pipeline.
  void add_sink(std::shared_ptr<hal::PoseSink> sink) { sinks_.push_back(std::move(sink)); }

  // One turn: wait up to timeout_ms for a frame, estimate, publish, poll the
  // sinks. Returns false once the source has ended.
  bool turn(int timeout_ms);

  // Replaces the model if `spec` compiles; otherwise keeps the current one and
  // returns the reason.
  std::string replace_model(const model::ModelSpec& spec, bool default_model);

  // A model compiled elsewhere (the loader thread, model_loader.hpp) from `spec`.
  void install_model(std::unique_ptr<core::Model> compiled, const model::ModelSpec& spec,
                     bool default_model);
  // A model file that could not even be read (SIGHUP): counted with the
  // models that did not compile.
  void count_model_refusal() { ++stats_.model_refusals; }
  // True when there are sinks and every one of them is closed for good.
  bool all_sinks_closed() const;

  const PipelineStats& stats() const { return stats_; }
  const hal::GloveSource& source() const { return *source_; }
  const std::vector<std::shared_ptr<hal::PoseSink>>& sinks() const { return sinks_; }
  core::Hand hand() const { return hand_; }
  const core::Output& last_output() const { return out_; }
  const core::GestureConfig& gesture_config() const { return gesture_cfg_; }
  // The frame of the last turn, or nullptr when that turn had none.
  const hal::RawFrame* turn_frame() const { return turn_had_frame_ ? &frame_ : nullptr; }
  bool source_ok() const { return !lost_; }
  // Extra status bits for the poses to come (e.g. kStatusCalibrating).
  void set_extra_status(std::uint8_t bits) { extra_status_ = bits; }
  const model::ModelSpec& spec() const { return spec_; }

 private:
  std::unique_ptr<hal::GloveSource> source_;
  std::vector<std::shared_ptr<hal::PoseSink>> sinks_;
  // The compiled model lives on the heap: it is large (tens of KiB at full
  // capacity) and the estimator only keeps a reference to it.
  std::unique_ptr<core::Model> model_;
  core::Estimator estimator_;
  // Gestures from the estimated angles (core/gestures.hpp): the model's
  // thresholds and hand frame, and the per-finger hysteresis state.
  core::GestureConfig gesture_cfg_{};
  core::GestureState gesture_state_{};
  core::Gestures gestures_{};
  model::ModelSpec spec_;  // what model_ was compiled from
  core::Output out_{};
  hal::RawFrame frame_{};
  bool turn_had_frame_ = false;
  std::uint8_t extra_status_ = 0;
  hal::Pose last_pose_{};
  std::uint32_t seq_ = 0;
  bool default_model_ = false;
  bool lost_ = false;
  core::Hand hand_ = core::Hand::right;
  PipelineStats stats_;
};

}  // namespace glovebridge::bridge
