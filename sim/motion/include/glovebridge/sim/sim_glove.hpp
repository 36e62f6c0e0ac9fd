#pragma once
// The simulated 5-sensor glove: plays a HandMotion through the sensor model
// (S = mcp + pip, thumb mcp + ip; eq. 4 inverted to 12-bit counts; optional
// noise) at a fixed rate, in real time or as fast as the reader asks.
#include <cstdint>
#include <memory>
#include <random>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/glove_source.hpp"
#include "glovebridge/hal/part_registry.hpp"
#include "glovebridge/sim/hand_motion.hpp"
#include "glovebridge/sim/sensor_model.hpp"

namespace glovebridge::sim {

struct SimGloveConfig {
  double rate_hz = 75.0;  // the 5DT Ultra's USB report rate
  bool realtime = true;   // pace frames by the clock; false = every read returns one
  SensorNoise noise;
  std::uint64_t seed = 1;
  // Glove lost at random points (soak and fault tests): before each frame, with
  // this probability, the glove is lost for `loss_frames` frame times (a read
  // then returns `lost`, the time goes on). Drawn from its own generator, so the
  // noise is the same with or without losses.
  double loss_rate = 0;
  std::uint64_t loss_frames = 10;
  model::Calibration calibration;  // the calibration the glove is assumed to have
};

class SimGlove final : public hal::GloveSource {
 public:
  SimGlove(std::unique_ptr<HandMotion> motion, SimGloveConfig cfg, const hal::Clock& clock);
  hal::ReadResult read(hal::RawFrame& out, int timeout_ms) override;
  hal::SourceStats stats() const override { return stats_; }
  std::string describe() const override;
  // The true joint angles of the last frame returned (for tests and the live view).
  const JointVector& last_joints() const { return last_joints_; }
  std::string last_label() const;

 private:
  std::unique_ptr<HandMotion> motion_;
  SimGloveConfig cfg_;
  const hal::Clock& clock_;
  std::mt19937_64 rng_;
  std::mt19937_64 loss_rng_;
  std::uint64_t lost_left_ = 0;  // frame times the glove is still lost
  std::uint64_t start_us_ = 0;
  std::uint64_t index_ = 0;
  bool started_ = false;
  JointVector last_joints_{};
  hal::SourceStats stats_;
};

// Board entries `source sim-synthetic [rate_hz= noise_deg= period_s= realtime= seed=
// loss_rate= loss_frames=]`
// and `source sim-play file=CSV [rate_hz= noise_deg= realtime= seed=]`. Returns
// nullptr for other types. `play_override`, when not empty, plays that file
// instead of the board's source (the bridge's --play).
std::unique_ptr<hal::GloveSource> make_sim_source(const hal::BoardEntry& entry,
                                                  const model::Calibration& cal,
                                                  const hal::Clock& clock,
                                                  const std::string& play_override = "");
// The same, knowing the model: `sim-synthetic cycle=model` performs its motions
// (make_model_cycle); `cycle=builtin` (the default) the hand-made grip/pinch/clamp.
std::unique_ptr<hal::GloveSource> make_sim_source(const hal::BoardEntry& entry,
                                                  const model::ModelSpec& model,
                                                  const hal::Clock& clock,
                                                  const std::string& play_override = "");

// The simulated sources in the registry of parts (hal/part_registry.hpp), made
// knowing `model` (which must outlive the list).
hal::PartTypes<hal::GloveSource> source_types(const model::ModelSpec& model);

}  // namespace glovebridge::sim
