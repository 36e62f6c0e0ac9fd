#pragma once
// The eq. 4 calibration as a state machine, driven by a button and shown on the
// LED, so the board can be calibrated with no terminal. Steps:
//   1..4  hold every MCP joint at 0, 30, 60, 90 degrees with the PIP joints
//         straight; press the button; hold still while the LED is steady on
//   5     close the hand in a grip; press; hold
//   6..   with `motions` (the model's key motions, issue 15): for each, open
//         the hand, press, and make the grasp at once; every frame of the
//         next `motion_ms` is kept (model/user_motions.hpp turns them into the
//         motion's trajectory)
// then the least-squares line per finger is fitted (calibration_fit.hpp). The
// LED blinks the step number while it waits for a press, is steady while it
// captures, and flashes fast on a failure (a sensor that did not move).
// The flow only consumes events and frames; run_calibration() below wires it to
// a GloveSource, a Button and a StatusLed.
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "glovebridge/calibration/calibration_fit.hpp"
#include "glovebridge/hal/glove_source.hpp"
#include "glovebridge/hal/inputs/button_led.hpp"
#include "glovebridge/hal/inputs/flex_range.hpp"

namespace glovebridge::calibration {

// The drivers the flow runs on (hal/inputs): the glove, the button, the LED.
using hal::GloveSource;
using hal::inputs::Button;
using hal::inputs::LedPattern;
using hal::inputs::PoseAverager;
using hal::inputs::StatusLed;

struct CalibrationOptions {
  std::vector<double> angles_deg{0, 30, 60, 90};
  bool grip = true;
  int settle_ms = 300;   // after the press, let the hand settle before capturing
  int capture_ms = 700;  // then average frames for this long
  int min_frames = 5;    // a capture with fewer frames is retried (glove gone?)
  // The model's motions to capture after the eq. 4 steps, in the model's
  // order (names as the model has them, MOTION or MOTION/VARIANT); none: the
  // eq. 4 steps alone.
  std::vector<std::string> motions;
  int motion_ms = 4000;        // a grasp from the open hand, and a moment held
  int motion_min_frames = 20;  // fewer (the glove stalled): the motion is asked again
};

// One motion as captured: every frame from the press to the end of its time.
struct MotionFrames {
  std::string motion;
  std::vector<RawFrame> frames;
};

class CalibrationFlow {
 public:
  enum class Phase { waiting, settling, capturing, done, failed };

  explicit CalibrationFlow(CalibrationOptions options = {});

  void press(std::uint64_t t_us);
  void frame(const RawFrame& f);
  // Advances time-based phases (settle -> capture -> next step).
  void tick(std::uint64_t t_us);

  Phase phase() const { return phase_; }
  int step() const { return step_ + 1; }  // 1-based
  int steps() const;
  // What the user should do now, one line.
  std::string prompt() const;
  LedPattern led() const;
  const std::optional<CalibrationResult>& result() const { return result_; }
  // The motion captures, one per CalibrationOptions::motions, once done.
  const std::vector<MotionFrames>& motions() const { return captured_; }
  const std::string& error() const { return error_; }

 private:
  void finish_capture();
  void finish_motion();
  int eq4_steps() const;
  bool on_motion_step() const { return step_ >= eq4_steps(); }
  // The motion this step captures (on a motion step only).
  const std::string& step_motion() const {
    return opt_.motions[static_cast<std::size_t>(step_ - eq4_steps())];
  }

  CalibrationOptions opt_;
  Phase phase_ = Phase::waiting;
  int step_ = 0;
  std::uint64_t phase_since_us_ = 0;
  PoseAverager avg_;
  std::vector<CalibrationPoint> points_;
  std::optional<CalibrationResult> result_;
  std::vector<MotionFrames> captured_;
  std::vector<RawFrame> motion_frames_;  // the motion being captured
  std::string error_;
};

// Runs the flow to its end: reads `source`, waits on `button`, shows the pattern
// on `led` (may be null), prints each prompt through `say`. Returns the result
// or throws std::runtime_error with the reason. `stop` (optional) aborts.
CalibrationResult run_calibration(GloveSource& source, Button& button, StatusLed* led,
                                  const CalibrationOptions& options,
                                  const std::function<void(const std::string&)>& say,
                                  const std::atomic<bool>* stop = nullptr);

}  // namespace glovebridge::calibration
