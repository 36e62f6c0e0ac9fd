// glovectl calibrate-live: the eq. 4 calibration on a live glove from a
// terminal. Prompts for each pose (MCP 0/30/60/90 deg with PIP straight, then a
// grip); Enter (or the board's button with --button) captures it. Writes the
// readings CSV that `glovectl calibrate --readings` turns into a model file,
// and optionally the fitted gain/offset as JSON. Both are written atomically.
#include <unistd.h>

#include <atomic>
#include <iostream>

#include "glovebridge/calibration/calibration_flow.hpp"
#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/inputs/source_factory.hpp"
#include "glovebridge/hal/stop_signal.hpp"
#include "glovebridge/model/eq4_fit.hpp"
#include "inputs_commands.hpp"

namespace glovebridge::glovectl {

void add_calibrate_live_command(CLI::App& app) {
  struct Args {
    std::string board, readings_out, result_out;
    bool use_button = false;
    int settle_ms = 300, capture_ms = 700;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("calibrate-live",
                                 "eq. 4 calibration on a live glove (Enter or the board's button)");
  cmd->add_option("--board", args->board, "board file (boards/*.board)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--readings-out", args->readings_out,
                  "readings CSV for `glovectl calibrate --readings`")
      ->required();
  cmd->add_option("--result-out", args->result_out, "also write the fitted gain/offset (JSON)");
  cmd->add_flag("--button", args->use_button,
                "use the board's gpio button and led instead of Enter");
  cmd->add_option("--settle-ms", args->settle_ms, "wait after each press before capturing")
      ->capture_default_str();
  cmd->add_option("--capture-ms", args->capture_ms, "average frames for this long")
      ->capture_default_str();
  cmd->callback([args] {
    const std::atomic<bool>* stop = hal::stop_on_signals();
    try {
      const hal::Board board = hal::load_board(args->board);
      auto src = hal::inputs::require_input_source(board);
      std::unique_ptr<hal::inputs::Button> button;
      std::unique_ptr<hal::inputs::StatusLed> led;
      if (args->use_button) {
        const hal::BoardEntry* b = board.find("gpio", "button");
        if (!b) throw hal::BoardError(board.file + ": --button, but no 'gpio button' line");
        button = hal::inputs::make_gpio_button(*b);
        if (const hal::BoardEntry* l = board.find("gpio", "led"))
          led = hal::inputs::make_gpio_led(*l);
      } else {
        button = std::make_unique<hal::inputs::TerminalButton>(STDIN_FILENO);
      }
      calibration::CalibrationOptions o;
      o.settle_ms = args->settle_ms;
      o.capture_ms = args->capture_ms;
      std::cerr << "calibrating with " << src->describe() << "\n";
      auto r = calibration::run_calibration(
          *src, *button, led.get(), o, [](const std::string& s) { std::cerr << s << "\n"; }, stop);
      calibration::save_calibration_readings(r, args->readings_out);
      if (!args->result_out.empty()) calibration::save_calibration(r, args->result_out);
      std::cout << "finger   gain_deg_per_count  offset_deg  rms_deg\n";
      const auto& names = model::kFingerNames;
      for (std::size_t f = 0; f < names.size(); ++f)
        std::printf("%-8s %18.6f %11.3f %8.3f\n", names[f], r.gain[f], r.offset[f], r.rms_deg[f]);
      for (std::size_t f = 0; f < names.size(); ++f)
        if (r.rms_deg[f] > model::kWarnResidualDeg)
          std::cerr << "warning: " << names[f] << " is " << r.rms_deg[f]
                    << " deg off its line on average; were the poses held still? Consider "
                       "calibrating again.\n";
      std::cout << "wrote " << args->readings_out << "\n";
    } catch (const hal::BoardError& e) {
      std::cerr << "glovectl calibrate-live: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    } catch (const std::runtime_error& e) {
      std::cerr << "glovectl calibrate-live: " << e.what() << "\n";
      throw CLI::RuntimeError(5);
    }
  });
}

}  // namespace glovebridge::glovectl
