#include "glovebridge/hal/raw_tty.hpp"

#include <cerrno>
#include <cstring>

namespace glovebridge::hal {

std::string make_raw_tty(int fd, speed_t speed) {
  termios t{};
  if (::tcgetattr(fd, &t) != 0) return std::string("not a terminal (") + std::strerror(errno) + ")";
  ::cfmakeraw(&t);
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS | CSIZE);
  t.c_cflag |= CS8 | CLOCAL | CREAD;
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  if (speed != B0) {
    ::cfsetispeed(&t, speed);
    ::cfsetospeed(&t, speed);
  }
  if (::tcsetattr(fd, TCSANOW, &t) != 0) return std::string("tcsetattr: ") + std::strerror(errno);
  return "";
}

}  // namespace glovebridge::hal
