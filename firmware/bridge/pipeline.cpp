#include "pipeline.hpp"

#include <stdexcept>

#include "glovebridge/hal/pose_gestures.hpp"
#include "glovebridge/model/compile.hpp"
#include "glovebridge/model/gesture_config.hpp"
#include "pose_convert.hpp"

namespace glovebridge::bridge {
namespace {

std::unique_ptr<core::Model> compile_or_throw(const model::ModelSpec& spec) {
  auto res = model::compile(spec);
  if (!res.ok()) throw std::runtime_error("model " + spec.name + ": " + res.errors.front());
  return std::make_unique<core::Model>(res.model);
}

}  // namespace

Pipeline::Pipeline(std::unique_ptr<hal::GloveSource> source, const model::ModelSpec& spec,
                   bool default_model, core::Hand hand)
    : source_(std::move(source)),
      model_(compile_or_throw(spec)),
      estimator_(*model_),
      gesture_cfg_(model::gesture_config(spec, *model_)),
      spec_(spec),
      default_model_(default_model),
      hand_(hand) {
  last_pose_.hand = hand;
}

std::string Pipeline::replace_model(const model::ModelSpec& spec, bool default_model) {
  auto res = model::compile(spec);
  if (!res.ok()) {
    ++stats_.model_refusals;
    return res.errors.front();
  }
  install_model(std::make_unique<core::Model>(res.model), spec, default_model);
  return "";
}

void Pipeline::install_model(std::unique_ptr<core::Model> compiled, const model::ModelSpec& spec,
                             bool default_model) {
  estimator_.set_model(*compiled);
  gesture_cfg_ = model::gesture_config(spec, *compiled);
  gesture_state_ = core::GestureState{};
  model_ = std::move(compiled);
  spec_ = spec;
  default_model_ = default_model;
  ++stats_.model_reloads;
}

bool Pipeline::all_sinks_closed() const {
  if (sinks_.empty()) return false;
  for (const auto& s : sinks_)
    if (!s->closed()) return false;
  return true;
}

bool Pipeline::turn(int timeout_ms) {
  const hal::ReadResult r = source_->read(frame_, timeout_ms);
  turn_had_frame_ = r == hal::ReadResult::frame;
  switch (r) {
    case hal::ReadResult::frame: {
      estimator_.step(frame_.counts, out_);
      std::uint8_t status = hal::kStatusSourceOk | extra_status_;
      if (default_model_) status |= hal::kStatusDefaultModel;
      core::detect_gestures(gesture_cfg_, out_.angle, gesture_state_, gestures_);
      last_pose_ = to_pose(out_, seq_++, frame_.t_us, status);
      last_pose_.hand = hand_;
      hal::store_gestures(gestures_, last_pose_);
      lost_ = false;
      ++stats_.poses;
      for (auto& s : sinks_) s->publish(last_pose_);
      break;
    }
    case hal::ReadResult::lost:
      // Tell every sink once: the last good angles, marked lost.
      if (!lost_) {
        ++stats_.losses;
        hal::Pose p = last_pose_;
        p.seq = seq_++;
        p.status =
            static_cast<std::uint8_t>((p.status & ~hal::kStatusSourceOk) | hal::kStatusSourceLost);
        for (auto& s : sinks_) s->publish(p);
        lost_ = true;
      }
      break;
    case hal::ReadResult::timeout:
      ++stats_.timeouts;
      break;
    case hal::ReadResult::ended:
      return false;
  }
  for (auto& s : sinks_) s->poll();
  return true;
}

}  // namespace glovebridge::bridge
