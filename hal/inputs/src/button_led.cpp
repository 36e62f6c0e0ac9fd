#include "glovebridge/hal/inputs/button_led.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>

#include "glovebridge/hal/clock.hpp"

namespace glovebridge::hal::inputs {

bool led_level(LedPattern p, int step, std::uint64_t t_us) {
  const std::uint64_t ms = t_us / 1000;
  switch (p) {
    case LedPattern::off:
      return false;
    case LedPattern::capturing:
      return true;
    case LedPattern::running:
      return ms % 1000 < 100;
    case LedPattern::fault:
      return ms % 200 < 100;
    case LedPattern::calibrate_step: {
      // N blinks of 150 ms on / 150 ms off, then 1 s dark.
      const std::uint64_t n = static_cast<std::uint64_t>(step < 1 ? 1 : step);
      const std::uint64_t cycle = n * 300 + 1000;
      const std::uint64_t in = ms % cycle;
      return in < n * 300 && in % 300 < 150;
    }
  }
  return false;
}

void LedDriver::update(std::uint64_t t_us) {
  if (!led_) return;
  const bool on = led_level(pattern_, step_, t_us);
  if (!last_ || *last_ != on) {
    led_->set(on);
    last_ = on;
  }
}

std::optional<ButtonEvent> TerminalButton::wait(int timeout_ms) {
  static const MonotonicClock clock;
  if (release_pending_) {
    release_pending_ = false;
    return ButtonEvent{false, clock.now_us()};
  }
  if (eof_) {
    if (timeout_ms > 0) ::poll(nullptr, 0, timeout_ms);
    return std::nullopt;
  }
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
  char buf[64];
  ssize_t n = ::read(fd_, buf, sizeof buf);
  if (n <= 0) {
    if (n == 0 || errno != EAGAIN) eof_ = true;
    return std::nullopt;
  }
  for (ssize_t i = 0; i < n; ++i) {
    if (buf[i] == '\n') {
      // One press per read, however many lines came: a held Enter key should
      // not race through several calibration steps.
      release_pending_ = true;
      return ButtonEvent{true, clock.now_us()};
    }
  }
  return std::nullopt;
}

}  // namespace glovebridge::hal::inputs
