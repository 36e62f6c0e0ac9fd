#pragma once
// glovectl subcommands that talk to a live glove (hal/inputs). main.cpp adds:
//   glovebridge::glovectl::add_capture_command(app);
//   glovebridge::glovectl::add_calibrate_live_command(app);
#include <CLI/CLI.hpp>

namespace glovebridge::glovectl {

void add_capture_command(CLI::App& app);
void add_calibrate_live_command(CLI::App& app);

}  // namespace glovebridge::glovectl
