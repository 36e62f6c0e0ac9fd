#pragma once
// The terminal the live view draws on: its size (TIOCGWINSZ), its resizes
// (SIGWINCH), and the escape sequences that move the cursor and clear, taken
// from the terminfo entry of $TERM through ncurses' libtinfo (Debian's
// libncurses-dev): the sequences of the terminal actually in use, and a clear
// answer when it has none (TERM=dumb, an unknown TERM, not a terminal).
#include <signal.h>

#include <cstdint>
#include <string>

namespace glovebridge::hal::outputs {

struct TerminalSize {
  int columns = 80;
  int rows = 24;
};

class Terminal {
 public:
  // Reads $TERM's entry for the terminal on `fd`. Never throws: without an
  // entry the terminal cannot move the cursor.
  explicit Terminal(int fd);
  ~Terminal();
  Terminal(const Terminal&) = delete;
  Terminal& operator=(const Terminal&) = delete;

  // The cursor can be put anywhere (cup) and a line cleared to its end (el);
  // false for a hard-copy terminal, TERM=dumb, an unknown TERM or no terminal.
  bool can_address() const { return can_address_; }
  // The size the kernel has for it; 80 x 24 when it says nothing.
  TerminalSize size() const;

  // The sequences (empty when the terminal has none).
  std::string move_to(int row, int column) const;  // cup
  const std::string& clear_to_line_end() const { return el_; }
  const std::string& clear_to_screen_end() const { return ed_; }
  const std::string& clear_screen() const { return clear_; }
  // The alternate screen and a hidden cursor while the view is up, and back.
  const std::string& enter() const { return enter_; }
  const std::string& leave() const { return leave_; }

 private:
  int fd_;
  bool can_address_ = false;
  std::string cup_;  // unexpanded
  std::string el_, ed_, clear_, enter_, leave_;
};

// Counts SIGWINCH from construction (a handler that only counts, SA_RESTART so
// no read of the glove is interrupted); the previous handler comes back after.
class ResizeWatch {
 public:
  ResizeWatch();
  ~ResizeWatch();
  ResizeWatch(const ResizeWatch&) = delete;
  ResizeWatch& operator=(const ResizeWatch&) = delete;
  std::uint32_t resizes() const;

 private:
  struct sigaction old_ {};
};

}  // namespace glovebridge::hal::outputs
