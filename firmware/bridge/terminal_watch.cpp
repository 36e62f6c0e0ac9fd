#include "terminal_watch.hpp"

#include <fcntl.h>
#include <unistd.h>

namespace glovebridge::bridge {
namespace {

// /dev/tty is the caller's controlling terminal; opening it fails (ENXIO) when
// there is none, from the start (a service) or since a hang-up.
bool controlling_terminal() {
  const int fd = ::open("/dev/tty", O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  ::close(fd);
  return true;
}

}  // namespace

TerminalWatch::TerminalWatch() : had_terminal_(controlling_terminal()) {}

bool TerminalWatch::hung_up() const { return had_terminal_ && !controlling_terminal(); }

}  // namespace glovebridge::bridge
