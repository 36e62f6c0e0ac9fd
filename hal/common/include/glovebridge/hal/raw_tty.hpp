#pragma once
// The one raw terminal setup, for the glove's serial port (hal/inputs), the
// OpenGloves adapter's port and PTY (hal/outputs) and the simulated glove's PTY
// (sim): bytes pass as they are written.
#include <termios.h>

#include <string>

namespace glovebridge::hal {

// Puts terminal `fd` into raw 8N1: no echo, no line editing, no CR/LF mapping,
// no flow control either way (XON/XOFF would eat bytes), modem lines ignored; a
// blocking read waits for one byte (cfmakeraw's VMIN 1, VTIME 0: a PTY's reader,
// such as the OpenGloves driver, inherits this, and a read of 0 would look like
// the end; our own ports are O_NONBLOCK). At `speed`, or at the speed it has for
// B0 (a PTY's is only nominal). "" when done; otherwise what failed:
// "not a terminal (ERRNO TEXT)" or "tcsetattr: ERRNO TEXT".
std::string make_raw_tty(int fd, speed_t speed = B0);

}  // namespace glovebridge::hal
