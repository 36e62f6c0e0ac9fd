// glovebridge-probe: open the inputs a board file names and show what they do,
// as JSON lines on stdout, with exit codes a shell script can test.
//   glovebridge-probe capture --board B [--count N] [--duration-ms D] [--idle-ms I]
//   glovebridge-probe capture --source "5dt-serial model=dg5 device=/dev/ttyUSB0" ...
//   glovebridge-probe button  --board B [--presses N] [--timeout-ms T]
//   glovebridge-probe led     --board B (--set on|off | --pattern P --duration-ms D)
//   glovebridge-probe calibrate --board B --out FILE [--enter]
//   glovebridge-probe check   BOARD...
// Exit codes: 0 ok, 1 usage or board error, 2 timed out / idle, 3 source ended,
// 4 device error (chip, line), 5 calibration failed.
#include <CLI/CLI.hpp>
#include <atomic>
#include <iostream>
#include <nlohmann/json.hpp>

#include "glovebridge/calibration/calibration_flow.hpp"
#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/inputs/capture.hpp"
#include "glovebridge/hal/inputs/source_factory.hpp"
#include "glovebridge/hal/stop_signal.hpp"

namespace hal = glovebridge::hal;
namespace in = glovebridge::hal::inputs;
using json = nlohmann::ordered_json;

namespace {

void emit(const json& j) { std::cout << j.dump() << "\n" << std::flush; }

// A board from --board FILE, or a one-line board from --source / --gpio text.
hal::Board board_from(const std::string& file, const std::string& source,
                      const std::vector<std::string>& gpio) {
  if (!file.empty()) return hal::load_board(file);
  std::string text = "board cli\n";
  text += "source " + (source.empty() ? std::string("none") : source) + "\n";
  for (const auto& g : gpio) text += "gpio " + g + "\n";
  return hal::parse_board(text, "<command line>");
}

const hal::BoardEntry& gpio_entry(const hal::Board& b, const std::string& role) {
  const hal::BoardEntry* e = b.find("gpio", role);
  if (!e) throw hal::BoardError(b.file + ": no 'gpio " + role + "' line");
  return *e;
}

}  // namespace

int main(int argc, char** argv) {
  const std::atomic<bool>& stop = *hal::stop_on_signals();
  CLI::App app{"glovebridge-probe: try a board's glove source, button and LED"};
  app.require_subcommand(1);
  std::string board_file, source_text;
  std::vector<std::string> gpio_text;
  auto add_board = [&](CLI::App* c) {
    c->add_option("--board", board_file, "board file (boards/*.board)");
    c->add_option("--source", source_text,
                  "a source line without a board, e.g. \"5dt-usb-hidraw product=0x10\"");
    c->add_option("--gpio", gpio_text,
                  "a gpio line without a board, e.g. \"button chip=gpiochip0 line=3\"");
  };

  in::CaptureOptions cap;
  auto* c_capture =
      app.add_subcommand("capture", "print frames from the glove source as JSON lines");
  add_board(c_capture);
  // Ranges: a negative count or time used to mean something nobody asked for.
  c_capture->add_option("--count", cap.count, "stop after N frames (0 = no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c_capture->add_option("--duration-ms", cap.duration_ms, "stop after D ms (0 = no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c_capture->add_option("--idle-ms", cap.idle_ms, "exit 2 after I ms without a frame (0 = never)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  bool stats_only = false;
  c_capture->add_flag("--stats-only", stats_only, "print only the start, lost and end lines");

  int presses = 1, timeout_ms = 10000;
  auto* c_button = app.add_subcommand("button", "print debounced button events");
  add_board(c_button);
  c_button->add_option("--presses", presses, "exit 0 after N presses")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  c_button->add_option("--timeout-ms", timeout_ms, "exit 2 if not done by then")
      ->check(CLI::Range(1, 86400000))
      ->capture_default_str();

  std::string led_set, led_pattern;
  long led_ms = 3000;
  auto* c_led = app.add_subcommand("led", "set the status LED or show a pattern");
  add_board(c_led);
  c_led->add_option("--set", led_set, "on or off")->check(CLI::IsMember({"on", "off"}));
  c_led->add_option("--pattern", led_pattern, "running, calibrating, capturing or fault")
      ->check(CLI::IsMember({"running", "calibrating", "capturing", "fault"}));
  c_led->add_option("--duration-ms", led_ms, "how long to show the pattern")
      ->check(CLI::Range(0L, 86400000L))
      ->capture_default_str();

  std::string cal_out;
  bool use_enter = false;
  auto* c_cal =
      app.add_subcommand("calibrate", "eq. 4 calibration with the button (or Enter) and LED");
  add_board(c_cal);
  c_cal->add_option("--out", cal_out, "where to store the result (JSON, written atomically)")
      ->required();
  c_cal->add_flag("--enter", use_enter, "use the Enter key instead of the board's button");

  std::vector<std::string> check_files;
  auto* c_check = app.add_subcommand("check", "check board files: every input entry accepted");
  c_check->add_option("boards", check_files, "board files")->required();

  CLI11_PARSE(app, argc, argv);

  try {
    if (c_check->parsed()) {
      int bad = 0;
      for (const auto& f : check_files) {
        try {
          hal::Board b = hal::load_board(f);
          for (const auto& e : b.entries) {
            const bool mine = hal::inputs::check_input_entry(b, e);
            emit({{"board", f},
                  {"line", e.line},
                  {"entry", e.keyword + " " + e.type},
                  {"inputs", mine}});
          }
        } catch (const hal::BoardError& ex) {
          ++bad;
          emit({{"board", f}, {"error", ex.what()}});
        }
      }
      return bad ? 1 : 0;
    }

    const hal::Board board = board_from(board_file, source_text, gpio_text);

    if (c_capture->parsed()) {
      auto src = hal::inputs::require_input_source(board);
      cap.frames = !stats_only;
      return in::capture_frames(*src, cap, std::cout, &stop);
    }
    if (c_button->parsed()) {
      auto button = hal::inputs::make_gpio_button(gpio_entry(board, "button"));
      emit({{"event", "start"}, {"button", button->describe()}});
      const hal::MonotonicClock clock;
      const std::uint64_t deadline =
          clock.now_us() + static_cast<std::uint64_t>(timeout_ms) * 1000u;
      int seen = 0;
      while (seen < presses && !stop) {
        const std::uint64_t now = clock.now_us();
        if (now >= deadline) {
          emit({{"event", "end"}, {"reason", "timeout"}, {"presses", seen}});
          return 2;
        }
        auto ev = button->wait(
            static_cast<int>(std::min<std::uint64_t>((deadline - now) / 1000 + 1, 100)));
        if (!ev) continue;
        emit({{"event", ev->pressed ? "press" : "release"}, {"t_us", ev->t_us}});
        if (ev->pressed) ++seen;
      }
      emit({{"event", "end"}, {"reason", stop ? "stopped" : "presses"}, {"presses", seen}});
      return 0;
    }
    if (c_led->parsed()) {
      auto led = hal::inputs::make_gpio_led(gpio_entry(board, "led"));
      if (!led_set.empty()) {
        led->set(led_set == "on");
        emit({{"event", "led"}, {"led", led->describe()}, {"on", led_set == "on"}});
        return 0;
      }
      if (led_pattern.empty()) throw CLI::ValidationError("led: give --set or --pattern");
      in::LedDriver drv(led.get());
      const auto p = led_pattern == "running"     ? in::LedPattern::running
                     : led_pattern == "capturing" ? in::LedPattern::capturing
                     : led_pattern == "fault"     ? in::LedPattern::fault
                                                  : in::LedPattern::calibrate_step;
      drv.show(p, 3);
      emit({{"event", "pattern"}, {"led", led->describe()}, {"pattern", led_pattern}});
      const hal::MonotonicClock clock;
      const std::uint64_t end = clock.now_us() + static_cast<std::uint64_t>(led_ms) * 1000u;
      while (clock.now_us() < end && !stop) {
        drv.update(clock.now_us());
        ::usleep(10000);
      }
      led->set(false);
      return 0;
    }
    if (c_cal->parsed()) {
      auto src = hal::inputs::require_input_source(board);
      std::unique_ptr<in::Button> button;
      if (use_enter)
        button = std::make_unique<in::TerminalButton>(0);
      else
        button = hal::inputs::make_gpio_button(gpio_entry(board, "button"));
      std::unique_ptr<in::StatusLed> led;
      if (const auto* e = board.find("gpio", "led")) led = hal::inputs::make_gpio_led(*e);
      try {
        auto r = glovebridge::calibration::run_calibration(
            *src, *button, led.get(), {},
            [](const std::string& s) {
              emit({{"event", "prompt"}, {"text", s}});
            },
            &stop);
        glovebridge::calibration::save_calibration(r, cal_out);
        emit({{"event", "calibrated"},
              {"out", cal_out},
              {"gain", r.gain},
              {"offset", r.offset},
              {"rms_deg", r.rms_deg}});
        return 0;
      } catch (const std::runtime_error& ex) {
        emit({{"event", "failed"}, {"error", ex.what()}});
        return 5;
      }
    }
  } catch (const hal::BoardError& ex) {
    emit({{"event", "error"}, {"error", ex.what()}});
    return 1;
  } catch (const CLI::Error& ex) {
    std::cerr << ex.what() << "\n";
    return 1;
  } catch (const std::exception& ex) {
    emit({{"event", "error"}, {"error", ex.what()}});
    return 4;
  }
  return 0;
}
