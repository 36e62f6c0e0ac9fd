// glovectl: the glovebridge host tool. One CLI11 program; each subcommand
// lives in its own cmd_<name>.cpp.
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"

// ---- Subcommands of other parts (capture, hid, can, ...): declare here. ----
namespace glovebridge::glovectl {
void add_hid_command(CLI::App& app);  // hal/outputs: host_tools/glovectl/cmd_hid.cpp
void add_can_command(CLI::App& app);  // hal/outputs: host_tools/glovectl/cmd_can.cpp
}  // namespace glovebridge::glovectl
// ---- end of declarations ----

int main(int argc, char** argv) {
  namespace g = glovebridge::glovectl;
  CLI::App app{"glovebridge host tool: fit, evaluate and calibrate glove models; drive its outputs",
               "glovectl"};
  app.require_subcommand(1);
  g::add_fit_command(app);
  g::add_eval_command(app);
  g::add_calibrate_command(app);
  // ---- Subcommands of other parts: add their add_<name>_command(app) calls here. ----
  g::add_hid_command(app);
  g::add_can_command(app);
  // ---- end of other parts ----
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "glovectl: error: " << e.what() << "\n";
    return g::kExitBadInput;
  }
  return g::kExitOk;
}
