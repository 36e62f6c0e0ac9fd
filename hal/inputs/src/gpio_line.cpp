#include "glovebridge/hal/inputs/gpio_line.hpp"

#include <gpiod.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace glovebridge::hal::inputs {
namespace {

[[noreturn]] void gpio_fail(const std::string& what) {
  throw std::runtime_error(what + ": " + std::strerror(errno));
}

// Opening: FILE:LINE of the board's gpio line (a config built by hand has none), what
// failed and errno's reason.
[[noreturn]] void gpio_fail(const GpioLineConfig& c, const std::string& what) {
  gpio_fail((c.where.empty() ? "" : c.where + ": ") + what);
}

int bias_flag(const std::string& bias) {
  if (bias == "disable") return GPIOD_LINE_REQUEST_FLAG_BIAS_DISABLE;
  if (bias == "pull-up") return GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_UP;
  if (bias == "pull-down") return GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_DOWN;
  return 0;
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

GpioLineConfig parse_gpio_entry(const BoardEntry& e) {
  if (e.keyword != "gpio" || (e.type != "button" && e.type != "led"))
    throw BoardError(e.where() + ": not a 'gpio button' or 'gpio led' entry");
  if (e.type == "button")
    e.check_keys({"chip", "line", "active_low", "bias", "debounce_ms", "consumer"});
  else
    e.check_keys({"chip", "line", "active_low", "consumer"});
  GpioLineConfig c;
  c.where = e.where();
  c.chip = e.get_or("chip", c.chip);
  c.line = e.require("line");
  c.active_low = e.get_bool("active_low", false);
  c.bias = e.get_or("bias", c.bias);
  if (c.bias != "as-is" && c.bias != "disable" && c.bias != "pull-up" && c.bias != "pull-down")
    e.refuse("bias=" + c.bias + " is not one of as-is disable pull-up pull-down");
  c.debounce_ms = static_cast<int>(e.get_int("debounce_ms", c.debounce_ms, 0, 1000));
  c.consumer = e.get_or("consumer", c.consumer);
  return c;
}

GpioLine::GpioLine(const GpioLineConfig& c, bool output) {
  chip_ = gpiod_chip_open_lookup(c.chip.c_str());
  if (!chip_) gpio_fail(c, "gpio chip '" + c.chip + "'");
  line_ = all_digits(c.line) ? gpiod_chip_get_line(chip_, static_cast<unsigned>(std::stoul(c.line)))
                             : gpiod_chip_find_line(chip_, c.line.c_str());
  if (!line_) {
    gpiod_chip_close(chip_);
    gpio_fail(c, "gpio line '" + c.line + "' on " + c.chip);
  }
  int flags = c.active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
  int r = output ? gpiod_line_request_output_flags(line_, c.consumer.c_str(), flags, 0)
                 : gpiod_line_request_both_edges_events_flags(line_, c.consumer.c_str(),
                                                              flags | bias_flag(c.bias));
  if (r != 0) {
    const int saved = errno;
    gpiod_chip_close(chip_);
    errno = saved;
    gpio_fail(c, "request gpio " + c.chip + " line " + c.line);
  }
  describe_ = std::string(gpiod_chip_name(chip_)) + " line " +
              std::to_string(gpiod_line_offset(line_)) + (c.active_low ? " (active low)" : "");
}

GpioLine::~GpioLine() {
  if (line_) gpiod_line_release(line_);
  if (chip_) gpiod_chip_close(chip_);
}

GpioButton::GpioButton(const GpioLineConfig& c, const Clock* clock)
    : line_(c, false),
      clock_(clock ? clock : &own_clock_),
      debounce_(static_cast<std::uint64_t>(c.debounce_ms) * 1000u) {
  // Start from the level the line has now, so a button held at start-up is not
  // reported as a press.
  int v = gpiod_line_get_value(line_.get());
  debounce_ = Debouncer(static_cast<std::uint64_t>(c.debounce_ms) * 1000u, v == 1);
}

std::optional<ButtonEvent> GpioButton::wait(int timeout_ms) {
  const std::uint64_t deadline =
      clock_->now_us() + static_cast<std::uint64_t>(std::max(timeout_ms, 0)) * 1000u;
  bool polled = false;  // even wait(0) must look at the line's events once
  for (;;) {
    const std::uint64_t now = clock_->now_us();
    const auto at = debounce_.sample_at();
    if (at && now >= *at) {
      // Quiet for the settle time: read the (active-low corrected) level.
      int v = gpiod_line_get_value(line_.get());
      if (v < 0) gpio_fail("read gpio " + line_.describe());
      if (auto ev = debounce_.sample(now, v == 1)) return ev;
      continue;
    }
    // A settle that ends after the deadline stays pending for the next call.
    if (now >= deadline && polled) return std::nullopt;
    const std::uint64_t until = at ? std::min(deadline, *at) : deadline;
    const std::uint64_t wait_us = until > now ? until - now : 0;
    timespec ts{static_cast<time_t>(wait_us / 1000000u),
                static_cast<long>((wait_us % 1000000u) * 1000u)};
    int r = gpiod_line_event_wait(line_.get(), &ts);
    polled = true;
    if (r < 0) gpio_fail("wait on gpio " + line_.describe());
    if (r == 1) {
      gpiod_line_event ev{};
      if (gpiod_line_event_read(line_.get(), &ev) != 0)
        gpio_fail("read event on gpio " + line_.describe());
      ++edges_;
      debounce_.edge(clock_->now_us());
    }
  }
}

GpioLed::GpioLed(const GpioLineConfig& c) : line_(c, true) {}

void GpioLed::set(bool on) {
  if (gpiod_line_set_value(line_.get(), on ? 1 : 0) != 0) gpio_fail("set gpio " + line_.describe());
}

}  // namespace glovebridge::hal::inputs
