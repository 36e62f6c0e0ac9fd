#pragma once
// The board's button and status LED around the pipeline (`gpio button`,
// `gpio led` in the board file). The LED shows the state at a glance (running,
// calibrating step N, capturing, fault); a button press starts the calibration
// flow (firmware/calibration/.../calibration_flow.hpp): the eq. 4 steps, then one capture of
// each of the model's motions (its trajectories become the user's, issue 15;
// `set calibrate_motions=no` in the board file keeps the eq. 4 steps alone),
// and further presses step through it. A finished calibration is handed back
// to the caller, which applies it and stores it atomically; a failed one
// changes nothing. With two gloves
// one press calibrates both hands together (the user makes each pose with both
// hands): a flow per hand, driven by the same presses, each fed its own glove's
// frames, each hand's result its own.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/raw_frame.hpp"
#include "glovebridge/model/model_spec.hpp"
#include "glovebridge/model/user_motions.hpp"

namespace glovebridge::hal::inputs {
class Button;
class StatusLed;
class LedDriver;
}  // namespace glovebridge::hal::inputs
namespace glovebridge::calibration {
class CalibrationFlow;
}  // namespace glovebridge::calibration

namespace glovebridge::bridge {

// One hand's finished calibration as the caller applied it: its line and
// what applying it said (stored in FILE, or refused and why).
struct AppliedCalibration {
  std::string hand;
  model::Calibration cal;
  std::string said;
};

class BoardIo {
 public:
  // The motions to capture for a hand (0 or 1, the board's order) when a
  // calibration starts: its running model's, in the model's order.
  using MotionNames = std::function<std::vector<std::string>(int hand)>;
  // Opens the board's button and LED lines, if it names them. Throws (naming
  // the board line) when a named line cannot be had. Without `motions` (or
  // with `set calibrate_motions=no`) the flow is the eq. 4 steps alone.
  explicit BoardIo(const hal::Board& board, MotionNames motions = {});
  // A button already made (a test's), one or two hands named as
  // core::hand_name does, no LED, no board settings (motions captured when
  // `motions` is given).
  BoardIo(std::unique_ptr<hal::inputs::Button> button, std::vector<std::string> hand_names,
          MotionNames motions);
  ~BoardIo();
  BoardIo(const BoardIo&) = delete;
  BoardIo& operator=(const BoardIo&) = delete;

  bool has_button() const { return button_ != nullptr; }
  bool has_led() const { return led_ != nullptr; }
  bool calibrating() const { return flows_[0] != nullptr || flows_[1] != nullptr; }

  using Frames = std::array<const hal::RawFrame*, 2>;  // per hand, in the board's order
  // A finished calibration of one hand: eq. 4's line, and each motion as the
  // glove read it (raw counts: the caller turns them into S with `cal`).
  struct Finished {
    model::Calibration cal;
    std::vector<model::MotionCapture> motions;
  };
  using Results = std::array<std::optional<Finished>, 2>;
  // One turn: read the button without waiting, feed each hand's frame (if this
  // turn had one) to its running calibration, update the LED. Returns each
  // hand's new calibration when one has just finished. `source_ok`: every
  // glove is delivering.
  Results turn(const Frames& frames, bool source_ok, std::uint64_t now_us);

  // The same calibration driven from elsewhere (the board's web page,
  // page_requests.hpp), between turns: start() is the first press (false when
  // one runs), next() a later press (false when none runs), abort() stops the
  // running one with nothing changed (false when none runs). `who` is said.
  bool start(const char* who);
  bool next(const char* who, std::uint64_t now_us);
  bool abort(const std::string& why);
  // Where the calibration is: the flow's own step, prompt and error, and the
  // last one's end when it failed or was stopped (empty after one finished:
  // the caller says how it applied it).
  struct State {
    bool running = false;
    int step = 0, steps = 0;
    std::string phase;  // waiting, settling, capturing
    std::string prompt, error, outcome;
  };
  State state() const;

 private:
  void begin(const char* who);
  void press_all(std::uint64_t now_us);
  std::unique_ptr<hal::inputs::Button> button_;
  std::unique_ptr<hal::inputs::StatusLed> led_;
  std::unique_ptr<hal::inputs::LedDriver> driver_;
  int hands_ = 1;  // the board's gloves, in its order
  std::string hand_names_[2];
  MotionNames motions_;
  std::unique_ptr<calibration::CalibrationFlow> flows_[2];
  // The flows run in step: the first running one speaks (prompts, LED) for all.
  calibration::CalibrationFlow* lead() const {
    return flows_[0] ? flows_[0].get() : flows_[1].get();
  }
  std::string last_prompt_, last_error_;
  std::string outcome_;  // State::outcome
};

}  // namespace glovebridge::bridge
