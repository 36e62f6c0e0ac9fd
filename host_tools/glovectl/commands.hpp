#pragma once
// glovectl subcommands: each cmd_<name>.cpp adds one to the app.
#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace glovebridge::glovectl {

void add_fit_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_response_command(CLI::App& app);
void add_convert_command(CLI::App& app);  // one recording (CSV, BVH) as joint CSV

// Exit codes shared by the subcommands (CLI11's own codes mean a usage error).
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;  // unreadable or malformed data, model or readings

// The callback of a subcommand whose run() returns an exit code and throws
// std::invalid_argument for a bad option value: the bad value becomes CLI11's
// usage error, named after the command ("glovectl view: ..."), and a non-zero
// code ends glovectl with that code.
template <typename Run>
std::function<void()> exit_code_callback(std::string command, Run run) {
  return [command = std::move(command), run = std::move(run)] {
    int rc = kExitOk;
    try {
      rc = run();
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError(command, e.what());
    }
    if (rc != kExitOk) throw CLI::RuntimeError(rc);
  };
}

// Subcommand `name` whose options fill one Args and whose run(const Args&)
// returns an exit code, wired through exit_code_callback with the name said
// once ("glovectl NAME: ..." in its usage errors). Returns the subcommand, for
// its options, and the Args they fill.
template <typename Args, typename Run>
std::pair<CLI::App*, std::shared_ptr<Args>> add_command(CLI::App& app, const std::string& name,
                                                        const std::string& about, Run run) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(name, about);
  cmd->callback(exit_code_callback("glovectl " + name, [args, run] { return run(*args); }));
  return {cmd, args};
}

// Parses and runs the chosen subcommand: CLI11's usage errors and codes as CLI11
// prints them, any other exception as "glovectl: error: ..." and kExitBadInput.
// One place for glovectl's main and the tests' partial glovectls.
inline int run_glovectl(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "glovectl: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace glovebridge::glovectl
