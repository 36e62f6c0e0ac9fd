// make_raw_tty replaced three raw setups (the glove's serial port, the
// OpenGloves port and PTY, the simulated glove's PTY), checked on a real PTY.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <string>

#include "glovebridge/hal/raw_tty.hpp"

namespace glovebridge::hal {
namespace {

struct Pty {
  int master = -1, slave = -1;
  Pty() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) return;
    slave = ::open(::ptsname(master), O_RDWR | O_NOCTTY);
  }
  ~Pty() {
    if (slave >= 0) ::close(slave);
    if (master >= 0) ::close(master);
  }
};

TEST(RawTty, MakesAPtyRaw8N1WithoutFlowControl) {
  Pty pty;
  ASSERT_GE(pty.slave, 0);
  termios t{};
  ASSERT_EQ(::tcgetattr(pty.slave, &t), 0);
  t.c_iflag |= IXON | IXOFF | IXANY | ICRNL;  // what the three callers must undo
  t.c_cflag |= CRTSCTS | PARENB | CSTOPB;
  ASSERT_EQ(::tcsetattr(pty.slave, TCSANOW, &t), 0);
  ASSERT_EQ(make_raw_tty(pty.slave, B57600), "");
  ASSERT_EQ(::tcgetattr(pty.slave, &t), 0);
  EXPECT_EQ(t.c_lflag & (ECHO | ICANON | ISIG | IEXTEN), 0u);
  EXPECT_EQ(t.c_iflag & (IXON | IXOFF | IXANY | ICRNL | INLCR | IGNCR), 0u);
  EXPECT_EQ(t.c_oflag & OPOST, 0u);
  EXPECT_EQ(t.c_cflag & (CSIZE | PARENB | CSTOPB | CRTSCTS), static_cast<tcflag_t>(CS8));
  EXPECT_EQ(t.c_cflag & (CLOCAL | CREAD), static_cast<tcflag_t>(CLOCAL | CREAD));
  EXPECT_EQ(t.c_cc[VMIN], 1);  // a blocking reader of the PTY waits for a byte
  EXPECT_EQ(t.c_cc[VTIME], 0);
  EXPECT_EQ(::cfgetospeed(&t), static_cast<speed_t>(B57600));
  ASSERT_EQ(make_raw_tty(pty.slave), "");  // B0: the speed stays
  ASSERT_EQ(::tcgetattr(pty.slave, &t), 0);
  EXPECT_EQ(::cfgetospeed(&t), static_cast<speed_t>(B57600));
  // Bytes pass as written: no CR/LF mapping either way.
  ASSERT_EQ(::write(pty.master, "a\rb\n", 4), 4);
  char buf[8] = {};
  ASSERT_EQ(::read(pty.slave, buf, sizeof buf), 4);
  EXPECT_EQ(std::string(buf, 4), "a\rb\n");
}

TEST(RawTty, SaysWhatIsNotATerminal) {
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  EXPECT_EQ(make_raw_tty(p[0], B9600), "not a terminal (Inappropriate ioctl for device)");
  ::close(p[0]);
  ::close(p[1]);
}

}  // namespace
}  // namespace glovebridge::hal
