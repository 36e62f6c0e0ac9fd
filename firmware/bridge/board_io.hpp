#pragma once
// The board's button and status LED around the pipeline (`gpio button`,
// `gpio led` in the board file). The LED shows the state at a glance (running,
// calibrating step N, capturing, fault); a button press starts the eq. 4
// calibration flow (hal/inputs/calibration_flow.hpp) and further presses step
// through it. A finished calibration is handed back to the caller, which applies
// it and stores it atomically; a failed one changes nothing.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/raw_frame.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::hal::inputs {
class Button;
class StatusLed;
class LedDriver;
class CalibrationFlow;
}  // namespace glovebridge::hal::inputs

namespace glovebridge::bridge {

class BoardIo {
 public:
  // Opens the board's button and LED lines, if it names them. Throws (naming
  // the board line) when a named line cannot be had.
  explicit BoardIo(const hal::Board& board);
  ~BoardIo();
  BoardIo(const BoardIo&) = delete;
  BoardIo& operator=(const BoardIo&) = delete;

  bool has_button() const { return button_ != nullptr; }
  bool has_led() const { return led_ != nullptr; }
  bool calibrating() const { return flow_ != nullptr; }

  // One turn: read the button without waiting, feed the frame (if this turn had
  // one) to a running calibration, update the LED. Returns a new calibration
  // when one has just finished.
  std::optional<model::Calibration> turn(const hal::RawFrame* frame, bool source_ok,
                                         std::uint64_t now_us);

 private:
  std::unique_ptr<hal::inputs::Button> button_;
  std::unique_ptr<hal::inputs::StatusLed> led_;
  std::unique_ptr<hal::inputs::LedDriver> driver_;
  std::unique_ptr<hal::inputs::CalibrationFlow> flow_;
  std::string last_prompt_;
};

}  // namespace glovebridge::bridge
