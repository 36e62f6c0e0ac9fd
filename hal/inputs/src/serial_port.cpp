#include "glovebridge/hal/inputs/serial_port.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "glovebridge/hal/raw_tty.hpp"
#include "glovebridge/hal/serial_speed.hpp"

namespace glovebridge::hal::inputs {

int open_serial(const std::string& path, int baud, std::string& why) {
  const speed_t speed = termios_speed(baud);
  if (speed == B0) {
    why = "unsupported baud rate " + std::to_string(baud);
    return -1;
  }
  int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    why = path + ": " + std::strerror(errno);
    return -1;
  }
  if (std::string failed = make_raw_tty(fd, speed); !failed.empty()) {
    why = path + ": " + failed;
    ::close(fd);
    return -1;
  }
  tcflush(fd, TCIOFLUSH);  // drop whatever piled up before we were listening
  return fd;
}

}  // namespace glovebridge::hal::inputs
