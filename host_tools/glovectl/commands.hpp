#pragma once
// glovectl subcommands: each cmd_<name>.cpp adds one to the app.
#include <CLI/CLI.hpp>

namespace glovebridge::glovectl {

void add_fit_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_response_command(CLI::App& app);

// Exit codes shared by the subcommands (CLI11's own codes mean a usage error).
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;  // unreadable or malformed data, model or readings

}  // namespace glovebridge::glovectl
