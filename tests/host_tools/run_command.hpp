#pragma once
// Runs a command line through the shell, as a user or a script would, and
// returns its exit code and its output (stdout, then stderr via 2>&1).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace glovebridge::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;
};

inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace glovebridge::testing
