#pragma once
// The button and the LED on GPIO lines through libgpiod 1.6 (the v1 API Debian 12
// ships; the character device /dev/gpiochipN, not the old sysfs interface).
//   gpio button chip=gpiochip0 line=17 active_low=yes bias=pull-up debounce_ms=30
//   gpio led    chip=gpiochip0 line=27 active_low=no
// chip= is anything gpiod_chip_open_lookup() takes (name, number, path, label);
// line= is an offset or a line name.
#include <memory>
#include <string>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/inputs/button_led.hpp"

struct gpiod_chip;
struct gpiod_line;

namespace glovebridge::hal::inputs {

struct GpioLineConfig {
  std::string chip = "gpiochip0";
  std::string line;
  bool active_low = false;
  std::string bias = "as-is";  // as-is, disable, pull-up, pull-down
  int debounce_ms = 30;
  std::string consumer = "glovebridge";
  std::string where;  // board file:line, for messages
};

// Checks a `gpio button` / `gpio led` entry; throws BoardError naming its line.
GpioLineConfig parse_gpio_entry(const BoardEntry& entry);

// Owns a chip handle and one requested line; releases both on destruction.
class GpioLine {
 public:
  GpioLine(const GpioLineConfig& config, bool output);
  ~GpioLine();
  GpioLine(const GpioLine&) = delete;
  GpioLine& operator=(const GpioLine&) = delete;
  gpiod_line* get() const { return line_; }
  std::string describe() const { return describe_; }

 private:
  gpiod_chip* chip_ = nullptr;
  gpiod_line* line_ = nullptr;
  std::string describe_;
};

// Throws std::runtime_error if the chip or line cannot be opened or requested.
class GpioButton final : public Button {
 public:
  explicit GpioButton(const GpioLineConfig& config, const Clock* clock = nullptr);
  std::optional<ButtonEvent> wait(int timeout_ms) override;
  std::string describe() const override { return "button " + line_.describe(); }
  std::uint64_t edges() const { return edges_; }

 private:
  GpioLine line_;
  MonotonicClock own_clock_;
  const Clock* clock_;
  Debouncer debounce_;
  std::uint64_t edges_ = 0;
};

class GpioLed final : public StatusLed {
 public:
  explicit GpioLed(const GpioLineConfig& config);
  void set(bool on) override;
  std::string describe() const override { return "LED " + line_.describe(); }

 private:
  GpioLine line_;
};

}  // namespace glovebridge::hal::inputs
