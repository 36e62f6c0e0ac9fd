#include "glovebridge/hal/outputs/opengloves_port.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "glovebridge/hal/raw_tty.hpp"
#include "glovebridge/hal/serial_speed.hpp"

namespace glovebridge::hal::outputs {
namespace {

// Raw 8N1 (hal/raw_tty.hpp). On a PTY the speed is only nominal, but setting
// it keeps one code path (the factory has refused any rate that is not
// standard); a rate that is not (only reachable by building the options by
// hand) is 115200. What fails is not reported: a port that stays cooked still
// carries the lines.
void make_raw(int fd, int baud) {
  const speed_t speed = termios_speed(baud);
  make_raw_tty(fd, speed == B0 ? B115200 : speed);
}

}  // namespace

int open_opengloves_tty(const std::string& device, int baud) {
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return -errno;
  if (::isatty(fd)) make_raw(fd, baud);
  return fd;
}

OpenGlovesPty create_opengloves_pty(int baud, const std::string& link) {
  OpenGlovesPty p;
  p.fd = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  auto fail = [&](const std::string& why) {
    if (p.fd >= 0) ::close(p.fd);
    throw std::runtime_error("opengloves: " + why);
  };
  if (p.fd < 0 || ::grantpt(p.fd) != 0 || ::unlockpt(p.fd) != 0)
    fail(std::string("cannot create a pty: ") + std::strerror(errno));
  char name[128];
  if (::ptsname_r(p.fd, name, sizeof name) != 0) fail("ptsname failed");
  p.slave = name;
  // The line discipline settings live on the slave; set them there once so the
  // reader gets raw bytes even if it never configures the port itself.
  const int slave = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave >= 0) {
    make_raw(slave, baud);
    ::close(slave);
  }
  if (!link.empty()) {
    ::unlink(link.c_str());
    if (::symlink(name, link.c_str()) != 0)
      fail("cannot link " + link + " -> " + name + ": " + std::strerror(errno));
  }
  return p;
}

bool discard_pty_input(const std::string& slave) {
  const int fd = ::open(slave.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  ::tcflush(fd, TCIFLUSH);
  ::close(fd);
  return true;
}

std::size_t tty_bytes_queued(int fd) {
  int queued = 0;
  if (::ioctl(fd, TIOCOUTQ, &queued) != 0 || queued < 0) return 0;
  return static_cast<std::size_t>(queued);
}

}  // namespace glovebridge::hal::outputs
