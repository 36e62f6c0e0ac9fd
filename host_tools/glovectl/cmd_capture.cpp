// glovectl capture: open the glove source a board file names and print its raw
// frames (12-bit counts, thumb..little) as JSON lines, then the source's
// counters. Exit 0 when done, 2 if no frame came for --idle-ms, 3 if a finite
// source ended first, 1 for a bad board file.
#include <atomic>
#include <iostream>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/inputs/capture.hpp"
#include "glovebridge/hal/inputs/source_factory.hpp"
#include "glovebridge/hal/stop_signal.hpp"
#include "inputs_commands.hpp"

namespace glovebridge::glovectl {

void add_capture_command(CLI::App& app) {
  struct Args {
    std::string board;
    hal::inputs::CaptureOptions capture;
    bool stats_only = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd =
      app.add_subcommand("capture", "print raw frames from a board's glove source as JSON lines");
  cmd->add_option("--board", args->board, "board file (boards/*.board)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--count", args->capture.count, "stop after N frames (0 = no limit)")
      ->capture_default_str();
  cmd->add_option("--duration-ms", args->capture.duration_ms, "stop after D ms (0 = no limit)")
      ->capture_default_str();
  cmd->add_option("--idle-ms", args->capture.idle_ms,
                  "exit 2 after I ms without a frame (0 = never)")
      ->capture_default_str();
  cmd->add_flag("--stats-only", args->stats_only, "print only the start, lost and end lines");
  cmd->callback([args] {
    const std::atomic<bool>* stop = hal::stop_on_signals();
    try {
      const hal::Board board = hal::load_board(args->board);
      auto src = hal::inputs::require_input_source(board);
      args->capture.frames = !args->stats_only;
      const int code = hal::inputs::capture_frames(*src, args->capture, std::cout, stop);
      if (code != 0) throw CLI::RuntimeError(code);
    } catch (const hal::BoardError& e) {
      std::cerr << "glovectl capture: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace glovebridge::glovectl
