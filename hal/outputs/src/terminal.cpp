#include "glovebridge/hal/outputs/terminal.hpp"

#include <curses.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <term.h>
#include <unistd.h>

// term.h defines its capabilities as macros (columns, lines, clear_screen, ...);
// the two that clash with TerminalSize's members go.
#undef columns
#undef lines

namespace glovebridge::hal::outputs {
namespace {

// A capability's string, or "" when the entry has none (0) or it is not a
// string capability ((char*)-1).
std::string capability(const char* name) {
  const char* s = tigetstr(name);
  if (s == nullptr || s == reinterpret_cast<const char*>(-1)) return {};
  return s;
}

// tputs expands padding ("$<5>") for the terminal; it writes one character at
// a time through a plain function, so the target string is a file-level one.
std::string* g_tputs_target = nullptr;
int put_one(int c) {
  g_tputs_target->push_back(static_cast<char>(c));
  return c;
}
std::string expanded(const char* s) {
  std::string out;
  if (s == nullptr) return out;
  g_tputs_target = &out;
  tputs(s, 1, put_one);
  g_tputs_target = nullptr;
  return out;
}

volatile sig_atomic_t g_resizes = 0;
extern "C" void count_resize(int) { g_resizes = g_resizes + 1; }

}  // namespace

Terminal::Terminal(int fd) : fd_(fd) {
  int err = 0;
  if (!::isatty(fd) || setupterm(nullptr, fd, &err) != OK) return;
  cup_ = capability("cup");
  el_ = expanded(capability("el").c_str());
  ed_ = expanded(capability("ed").c_str());
  clear_ = expanded(capability("clear").c_str());
  enter_ = expanded(capability("smcup").c_str()) + expanded(capability("civis").c_str());
  leave_ = expanded(capability("cnorm").c_str()) + expanded(capability("rmcup").c_str());
  can_address_ = tigetflag("hc") <= 0 && !cup_.empty() && !el_.empty() && !clear_.empty();
}

Terminal::~Terminal() {
  if (cur_term != nullptr) del_curterm(cur_term);
}

TerminalSize Terminal::size() const {
  TerminalSize s;
  winsize w{};
  if (::ioctl(fd_, TIOCGWINSZ, &w) == 0 && w.ws_col > 0 && w.ws_row > 0) {
    s.columns = w.ws_col;
    s.rows = w.ws_row;
  }
  return s;
}

std::string Terminal::move_to(int row, int column) const {
  if (cup_.empty()) return {};
  return expanded(tiparm(cup_.c_str(), row, column));
}

ResizeWatch::ResizeWatch() {
  struct sigaction sa {};
  sa.sa_handler = count_resize;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGWINCH, &sa, &old_);
}

ResizeWatch::~ResizeWatch() { ::sigaction(SIGWINCH, &old_, nullptr); }

std::uint32_t ResizeWatch::resizes() const { return static_cast<std::uint32_t>(g_resizes); }

}  // namespace glovebridge::hal::outputs
