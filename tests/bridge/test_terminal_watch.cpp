// A terminal hang-up stops the bridge instead of logging "model reloaded"
// (issue 25); a SIGHUP while its terminal is there still reloads. The real
// glovebridge runs as the session leader of a real PTY (forkpty), as in a
// terminal window; closing the PTY's master is the hang-up. stderr goes to a
// pipe so the test reads what the bridge said. Every wait is bounded (20 s).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

#include "terminal_watch.hpp"

namespace glovebridge::bridge {
namespace {

constexpr int kWaitMs = 20'000;

struct Bridge {
  pid_t pid = -1;
  int master = -1;  // the terminal
  int err = -1;     // the bridge's stderr
  std::string said;

  Bridge() {
    int p[2];
    if (::pipe2(p, O_CLOEXEC) != 0) return;
    pid = ::forkpty(&master, nullptr, nullptr, nullptr);
    if (pid == 0) {
      ::dup2(p[1], STDERR_FILENO);
      // The JSON lines go elsewhere: written to the PTY, a hang-up would also
      // stop the bridge through its closed stdout (EIO), racing the SIGHUP path
      // this test is about (seen under load).
      const int null_fd = ::open("/dev/null", O_WRONLY);
      if (null_fd >= 0) ::dup2(null_fd, STDOUT_FILENO);
      const std::string board = std::string(GLOVEBRIDGE_SOURCE_DIR) + "/boards/sim.board";
      ::execl(GLOVEBRIDGE_BRIDGE_EXE, GLOVEBRIDGE_BRIDGE_EXE, "--board", board.c_str(), "--view",
              "json", static_cast<char*>(nullptr));
      _exit(127);
    }
    ::close(p[1]);
    err = p[0];
  }
  ~Bridge() {
    if (pid > 0 && ::waitpid(pid, nullptr, WNOHANG) == 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
    if (master >= 0) ::close(master);
    if (err >= 0) ::close(err);
  }
  // Reads stderr until it holds `text` (true) or kWaitMs pass or it ends.
  bool wait_for(const std::string& text) {
    while (said.find(text) == std::string::npos) {
      pollfd fds[2] = {{err, POLLIN, 0}, {master, POLLIN, 0}};
      if (::poll(fds, master >= 0 ? 2 : 1, kWaitMs) <= 0) return false;
      char buf[4096];
      if (master >= 0 && (fds[1].revents & POLLIN)) (void)::read(master, buf, sizeof buf);
      if (fds[0].revents & (POLLIN | POLLHUP)) {
        const ssize_t n = ::read(err, buf, sizeof buf);
        if (n <= 0) return said.find(text) != std::string::npos;
        said.append(buf, static_cast<std::size_t>(n));
      }
    }
    return true;
  }
  // The exit status, or -1 when it did not end within kWaitMs.
  int wait_exit() {
    for (int waited = 0; waited < kWaitMs; waited += 10) {
      int st = 0;
      if (::waitpid(pid, &st, WNOHANG) == pid) {
        pid = -1;
        return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      }
      ::usleep(10'000);
    }
    return -1;
  }
};

TEST(TerminalWatch, AHangUpStopsTheBridgeWithoutAReload) {
  Bridge b;
  ASSERT_GT(b.pid, 0);
  ASSERT_TRUE(b.wait_for("glovebridge: board sim")) << b.said;
  ::close(b.master);  // the window closes: the kernel hangs the terminal up
  b.master = -1;
  EXPECT_TRUE(b.wait_for("the terminal hung up; stopping")) << b.said;
  EXPECT_EQ(b.wait_exit(), 0) << b.said;
  EXPECT_EQ(b.said.find("model reloaded"), std::string::npos) << b.said;
}

TEST(TerminalWatch, ASighupWhileTheTerminalIsThereStillReloads) {
  Bridge b;
  ASSERT_GT(b.pid, 0);
  ASSERT_TRUE(b.wait_for("glovebridge: board sim")) << b.said;
  ::kill(b.pid, SIGHUP);
  EXPECT_TRUE(b.wait_for("model reloaded")) << b.said;
  EXPECT_EQ(b.said.find("hung up"), std::string::npos) << b.said;
  ::kill(b.pid, SIGTERM);
  EXPECT_EQ(b.wait_exit(), 0) << b.said;
}

TEST(TerminalWatch, WithoutATerminalThereIsNoHangUp) {
  // This test program may or may not run in a terminal; a child in a session
  // of its own has none, as under systemd.
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setsid();
    _exit(TerminalWatch().hung_up() ? 1 : 0);
  }
  int st = 0;
  ASSERT_EQ(::waitpid(pid, &st, 0), pid);
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);
}

}  // namespace
}  // namespace glovebridge::bridge
