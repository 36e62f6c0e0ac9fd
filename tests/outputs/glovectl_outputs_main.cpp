// A glovectl with only the hid and can subcommands, so tests/outputs can run the
// real cmd_hid.cpp / cmd_can.cpp without the rest of glovectl.
#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace glovebridge::glovectl {
void add_hid_command(CLI::App& app);
void add_can_command(CLI::App& app);
}  // namespace glovebridge::glovectl

int main(int argc, char** argv) {
  CLI::App app{"glovectl (hid and can only, for tests)", "glovectl"};
  app.require_subcommand(1);
  glovebridge::glovectl::add_hid_command(app);
  glovebridge::glovectl::add_can_command(app);
  return glovebridge::glovectl::run_glovectl(app, argc, argv);
}
