#include "glovebridge/sim/sim_glove.hpp"

#include <time.h>

#include <cmath>
#include <sstream>

namespace glovebridge::sim {

SimGlove::SimGlove(std::unique_ptr<HandMotion> motion, SimGloveConfig cfg, const hal::Clock& clock)
    : motion_(std::move(motion)),
      cfg_(cfg),
      clock_(clock),
      rng_(cfg.seed),
      loss_rng_(cfg.seed ^ 0x9e3779b97f4a7c15ull) {
  if (!(cfg_.rate_hz > 0)) cfg_.rate_hz = 75.0;
}

hal::ReadResult SimGlove::read(hal::RawFrame& out, int timeout_ms) {
  if (!started_) {
    start_us_ = clock_.now_us();
    started_ = true;
  }
  const double t = static_cast<double>(index_) / cfg_.rate_hz;
  const std::uint64_t due = start_us_ + static_cast<std::uint64_t>(std::llround(t * 1e6));
  if (cfg_.realtime) {
    const std::uint64_t now = clock_.now_us();
    if (due > now) {
      const std::uint64_t wait = due - now;
      const std::uint64_t limit =
          static_cast<std::uint64_t>(timeout_ms < 0 ? 0 : timeout_ms) * 1000;
      const std::uint64_t sleep_us = wait < limit ? wait : limit;
      timespec ts{static_cast<time_t>(sleep_us / 1000000),
                  static_cast<long>((sleep_us % 1000000) * 1000)};
      nanosleep(&ts, nullptr);
      if (clock_.now_us() < due) return hal::ReadResult::timeout;
    }
  }
  if (lost_left_ == 0 && cfg_.loss_rate > 0 &&
      std::uniform_real_distribution<double>(0, 1)(loss_rng_) < cfg_.loss_rate) {
    lost_left_ = cfg_.loss_frames;
    ++stats_.losses;
  }
  if (lost_left_ > 0) {
    --lost_left_;
    ++index_;  // the glove's time goes on while it is lost
    return hal::ReadResult::lost;
  }
  JointVector joints{};
  if (!motion_->at(t, joints)) return hal::ReadResult::ended;
  last_joints_ = joints;
  const SensorVector s = apply_noise(sensors_from_joints(joints), cfg_.noise, rng_);
  out.counts = counts_from_sensors(cfg_.calibration, s);
  out.t_us = due;
  ++index_;
  ++stats_.frames;
  return hal::ReadResult::frame;
}

std::string SimGlove::describe() const {
  std::ostringstream o;
  o << "simulated glove at " << cfg_.rate_hz << " Hz, noise " << cfg_.noise.sigma_deg << " deg"
    << (cfg_.realtime ? "" : ", as fast as read");
  return o.str();
}

std::string SimGlove::last_label() const {
  return index_ == 0 ? "" : motion_->label(static_cast<double>(index_ - 1) / cfg_.rate_hz);
}

namespace {

const std::vector<std::string> kSimKeys = {"rate_hz",  "noise_deg", "period_s",
                                           "realtime", "seed",      "file",
                                           "cycle",    "loss_rate", "loss_frames"};

std::unique_ptr<hal::GloveSource> make_source(const hal::BoardEntry& e,
                                              const model::Calibration& cal,
                                              const model::ModelSpec* spec, const hal::Clock& clock,
                                              const std::string& play_override) {
  const bool play = !play_override.empty() || e.type == "sim-play";
  if (play_override.empty() && e.type != "sim-synthetic" && e.type != "sim-play") return nullptr;
  if (e.type == "sim-synthetic" || e.type == "sim-play") e.check_keys(kSimKeys);
  SimGloveConfig cfg;
  cfg.calibration = cal;
  cfg.rate_hz = e.get_double("rate_hz", 75.0, 1.0, 10000.0);
  cfg.noise.sigma_deg = e.get_double("noise_deg", 0.0, 0.0, 90.0);
  cfg.realtime = e.get_bool("realtime", true);
  cfg.seed = e.get_unsigned("seed", 1, UINT64_MAX);
  cfg.loss_rate = e.get_double("loss_rate", 0.0, 0.0, 1.0);
  cfg.loss_frames = static_cast<std::uint64_t>(e.get_int("loss_frames", 10, 1, 1000000));
  std::unique_ptr<HandMotion> motion;
  if (play) {
    const std::string file = play_override.empty() ? e.require("file") : play_override;
    motion = make_recording_player(read_joint_csv(file));
  } else {
    const std::string cycle = e.get("cycle").value_or("builtin");
    if (cycle != "builtin" && cycle != "model")
      throw hal::BoardError(e.where() + ": cycle must be builtin or model, not '" + cycle + "'");
    if (cycle == "model" && spec == nullptr)
      throw hal::BoardError(e.where() + ": cycle=model needs the model (not known here)");
    motion = cycle == "model" ? make_model_cycle(*spec, e.get_double("period_s", 3.0, 0.1, 3600.0))
                              : make_synthetic_cycle(e.get_double("period_s", 2.0, 0.1, 3600.0));
  }
  return std::make_unique<SimGlove>(std::move(motion), cfg, clock);
}

}  // namespace

std::unique_ptr<hal::GloveSource> make_sim_source(const hal::BoardEntry& e,
                                                  const model::Calibration& cal,
                                                  const hal::Clock& clock,
                                                  const std::string& play_override) {
  return make_source(e, cal, nullptr, clock, play_override);
}

std::unique_ptr<hal::GloveSource> make_sim_source(const hal::BoardEntry& e,
                                                  const model::ModelSpec& model,
                                                  const hal::Clock& clock,
                                                  const std::string& play_override) {
  return make_source(e, model.calibration, &model, clock, play_override);
}

hal::PartTypes<hal::GloveSource> source_types(const model::ModelSpec& model) {
  hal::PartTypes<hal::GloveSource> types;
  for (const char* type : {"sim-synthetic", "sim-play"})
    types.push_back(
        {"source", type, kSimKeys, [&model](const hal::BoardEntry& e, const hal::PartContext& c) {
           return make_source(e, model.calibration, &model, *c.clock, "");
         }});
  return types;
}

}  // namespace glovebridge::sim
