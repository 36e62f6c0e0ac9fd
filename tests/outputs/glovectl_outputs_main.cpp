// A glovectl with only the hid and can subcommands, so tests/outputs can run the
// real cmd_hid.cpp / cmd_can.cpp without the rest of glovectl.
#include <CLI/CLI.hpp>
#include <iostream>

namespace glovebridge::glovectl {
void add_hid_command(CLI::App& app);
void add_can_command(CLI::App& app);
}  // namespace glovebridge::glovectl

int main(int argc, char** argv) {
  CLI::App app{"glovectl (hid and can only, for tests)", "glovectl"};
  app.require_subcommand(1);
  glovebridge::glovectl::add_hid_command(app);
  glovebridge::glovectl::add_can_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "glovectl: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
