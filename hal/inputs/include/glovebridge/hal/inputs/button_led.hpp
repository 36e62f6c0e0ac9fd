#pragma once
// The board's one button and one status LED, as small interfaces: the GPIO
// backends (gpio_line.hpp, libgpiod) drive real lines; TerminalButton lets Enter
// on a terminal (or a byte on a pipe) stand in for the button, which is how
// `glovectl calibrate` runs the same flow from a keyboard.
//
// Debouncing is "settle, then sample": every edge restarts a settle timer, and
// only when the line has been quiet for the settle time is its level read and,
// if it changed, reported. Bounces shorter than the settle time never show.
#include <cstdint>
#include <optional>
#include <string>

namespace glovebridge::hal::inputs {

struct ButtonEvent {
  bool pressed = false;  // true = went down, false = came up
  std::uint64_t t_us = 0;
};

class Button {
 public:
  virtual ~Button() = default;
  // Waits at most timeout_ms for a debounced change.
  virtual std::optional<ButtonEvent> wait(int timeout_ms) = 0;
  virtual std::string describe() const = 0;
};

class StatusLed {
 public:
  virtual ~StatusLed() = default;
  virtual void set(bool on) = 0;
  virtual std::string describe() const = 0;
};

class Debouncer {
 public:
  explicit Debouncer(std::uint64_t settle_us, bool initial_level = false)
      : settle_us_(settle_us), stable_(initial_level) {}
  void edge(std::uint64_t t_us) {
    pending_ = true;
    last_edge_us_ = t_us;
  }
  // When the level should next be sampled; nullopt when no edge is pending.
  std::optional<std::uint64_t> sample_at() const {
    if (!pending_) return std::nullopt;
    return last_edge_us_ + settle_us_;
  }
  // Offer the current level at time t: a change is reported once the line has
  // been quiet for the settle time and its level differs from the last one reported.
  std::optional<ButtonEvent> sample(std::uint64_t t_us, bool level) {
    if (!pending_ || t_us < last_edge_us_ + settle_us_) return std::nullopt;
    pending_ = false;
    if (level == stable_) return std::nullopt;  // a glitch that came back
    stable_ = level;
    return ButtonEvent{level, t_us};
  }
  bool level() const { return stable_; }

 private:
  std::uint64_t settle_us_;
  bool stable_;
  bool pending_ = false;
  std::uint64_t last_edge_us_ = 0;
};

// Status patterns. Each is distinct at a glance: running = short blink each
// second; calibrating step N = N quick blinks then a pause (which pose to hold);
// capturing = steady on (hold still); fault = fast 5 Hz flashing; off.
enum class LedPattern { off, running, calibrate_step, capturing, fault };

// Level of the LED for `pattern` at time t (step: 1-based for calibrate_step).
bool led_level(LedPattern pattern, int step, std::uint64_t t_us);

// Keeps a StatusLed showing a pattern; call update() often (every ~20 ms).
class LedDriver {
 public:
  explicit LedDriver(StatusLed* led) : led_(led) {}
  void show(LedPattern p, int step = 0) {
    pattern_ = p;
    step_ = step;
  }
  void update(std::uint64_t t_us);
  LedPattern pattern() const { return pattern_; }
  int step() const { return step_; }

 private:
  StatusLed* led_;
  LedPattern pattern_ = LedPattern::off;
  int step_ = 0;
  std::optional<bool> last_;
};

// A "button" on a file descriptor: each newline read is a press followed by a
// release. fd 0 for a terminal; a pipe in tests and scripts.
class TerminalButton final : public Button {
 public:
  explicit TerminalButton(int fd) : fd_(fd) {}
  std::optional<ButtonEvent> wait(int timeout_ms) override;
  std::string describe() const override { return "Enter key (fd " + std::to_string(fd_) + ")"; }

 private:
  int fd_;
  bool release_pending_ = false;
  bool eof_ = false;
};

}  // namespace glovebridge::hal::inputs
