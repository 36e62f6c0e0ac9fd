// glovectl: the glovebridge host tool. One CLI11 program; each subcommand
// lives in its own cmd_<name>.cpp.
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "inputs_commands.hpp"  // capture, calibrate-live (hal/inputs)

// Subcommands of the outputs (hal/outputs): hid, can.
namespace glovebridge::glovectl {
void add_hid_command(CLI::App& app);
void add_can_command(CLI::App& app);
void add_joystick_command(CLI::App& app);  // joystick (evdev, the HID joystick part)
void add_view_command(CLI::App& app);      // view (the web view)
void add_record_command(CLI::App& app);    // record (joint CSV, BVH)
}  // namespace glovebridge::glovectl

int main(int argc, char** argv) {
  namespace g = glovebridge::glovectl;
  CLI::App app{"glovebridge host tool: fit, evaluate and calibrate glove models", "glovectl"};
  app.require_subcommand(1);
  g::add_fit_command(app);
  g::add_eval_command(app);
  g::add_calibrate_command(app);
  g::add_response_command(app);
  g::add_convert_command(app);
  g::add_capture_command(app);
  g::add_calibrate_live_command(app);
  g::add_hid_command(app);
  g::add_can_command(app);
  g::add_joystick_command(app);
#ifdef GLOVECTL_HAVE_VIEW
  g::add_view_command(app);
  g::add_record_command(app);
#endif
  return g::run_glovectl(app, argc, argv);
}
