// The bridge under systemd (issue 18): READY=1 once it is set up, WATCHDOG=1
// from its frame loop while the loop turns, STOPPING=1 at the end. Checked the
// way systemd sees it: a unix datagram socket named by NOTIFY_SOCKET, with
// WATCHDOG_USEC, given to the real glovebridge program. Every wait is on the
// socket or the process, bounded generously (a busy machine only makes it slower).
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "service_notifier.hpp"

namespace glovebridge::bridge {

namespace {

constexpr int kWaitMs = 20'000;

// A notify socket in a fresh folder, as systemd makes one for a unit.
class NotifySocket {
 public:
  NotifySocket() {
    std::string t = (std::filesystem::temp_directory_path() / "gb-notify-XXXXXX").string();
    dir_ = ::mkdtemp(t.data());
    path_ = dir_ + "/notify";
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::strncpy(a.sun_path, path_.c_str(), sizeof a.sun_path - 1);
    bound_ = ::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
  }
  ~NotifySocket() {
    ::close(fd_);
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  bool bound() const { return bound_; }
  const std::string& path() const { return path_; }
  const std::string& dir() const { return dir_; }
  // The next datagram, or "" when none came within `ms`.
  std::string next(int ms = kWaitMs) const {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, ms) != 1) return "";
    char buf[4096];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  }

 private:
  std::string dir_, path_;
  int fd_ = -1;
  bool bound_ = false;
};

// Starts the bridge with `env` added to its environment; stdout and stderr go
// to files in `dir`.
pid_t start_bridge(const std::vector<std::string>& args, const std::vector<std::string>& env,
                   const std::string& dir) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  for (const auto& e : env) ::putenv(const_cast<char*>(e.c_str()));
  if (!freopen((dir + "/out").c_str(), "w", stdout) ||
      !freopen((dir + "/err").c_str(), "w", stderr))
    _exit(126);
  std::vector<char*> argv;
  std::string exe = GLOVEBRIDGE_BRIDGE_EXE;
  argv.push_back(exe.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(exe.c_str(), argv.data());
  _exit(127);
}

int wait_exit(pid_t pid) {
  int st = 0;
  if (::waitpid(pid, &st, 0) != pid) return -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

const std::string kBoard = std::string(GLOVEBRIDGE_SOURCE_DIR) + "/boards/sim.board";

}  // namespace

TEST(ServiceNotify, ReadyThenWatchdogPingsFromTheLoopThenStopping) {
  NotifySocket sock;
  ASSERT_TRUE(sock.bound()) << sock.path();
  // 200 ms: a ping at least every 100 ms while the loop turns (75 Hz paced sim).
  const pid_t pid =
      start_bridge({"--board", kBoard, "--view", "none"},
                   {"NOTIFY_SOCKET=" + sock.path(), "WATCHDOG_USEC=200000"}, sock.dir());
  ASSERT_GT(pid, 0);
  const std::string first = sock.next();
  EXPECT_EQ(first.rfind("READY=1\n", 0), 0u) << "first message: '" << first << "'";
  EXPECT_NE(first.find("STATUS=streaming from"), std::string::npos) << first;
  int pings = 0;
  for (int i = 0; i < 10; ++i) {
    const std::string m = sock.next();
    ASSERT_EQ(m, "WATCHDOG=1") << "message " << i << " after READY=1";
    ++pings;
  }
  EXPECT_EQ(pings, 10);
  ::kill(pid, SIGTERM);
  // Pings may still be queued before the last message.
  std::string m;
  do m = sock.next();
  while (m == "WATCHDOG=1");
  EXPECT_EQ(m, "STOPPING=1");
  EXPECT_EQ(wait_exit(pid), 0);
}

TEST(ServiceNotify, NoWatchdogAskedMeansNoPings) {
  NotifySocket sock;
  ASSERT_TRUE(sock.bound());
  const pid_t pid =
      start_bridge({"--board", kBoard, "--view", "none", "--fast", "--frames", "3000"},
                   {"NOTIFY_SOCKET=" + sock.path()}, sock.dir());
  ASSERT_GT(pid, 0);
  EXPECT_EQ(wait_exit(pid), 0);  // the bridge ends by itself after 3000 frames
  EXPECT_EQ(sock.next().rfind("READY=1\n", 0), 0u);
  EXPECT_EQ(sock.next(), "STOPPING=1");
  EXPECT_EQ(sock.next(0), "");  // nothing else was sent
}

TEST(ServiceNotify, WatchdogForAnotherProcessIsNotOurs) {
  // WATCHDOG_PID names the process the watchdog is for (sd_watchdog_enabled(3)).
  NotifySocket sock;
  ASSERT_TRUE(sock.bound());
  const pid_t pid = start_bridge(
      {"--board", kBoard, "--view", "none", "--fast", "--frames", "3000"},
      {"NOTIFY_SOCKET=" + sock.path(), "WATCHDOG_USEC=1000", "WATCHDOG_PID=1"}, sock.dir());
  ASSERT_GT(pid, 0);
  EXPECT_EQ(wait_exit(pid), 0);
  EXPECT_EQ(sock.next().rfind("READY=1\n", 0), 0u);
  EXPECT_EQ(sock.next(), "STOPPING=1");
  EXPECT_EQ(sock.next(0), "");
}

TEST(ServiceNotifier, PingsAtHalfTheIntervalOfTheLoopsClock) {
  NotifySocket sock;
  ASSERT_TRUE(sock.bound());
  ::setenv("NOTIFY_SOCKET", sock.path().c_str(), 1);
  ::setenv("WATCHDOG_USEC", "100000", 1);
  glovebridge::bridge::ServiceNotifier n;
  ::unsetenv("WATCHDOG_USEC");  // read once, by the constructor
  EXPECT_EQ(n.watchdog_usec(), 100000u);
  n.loop_alive(1'000'000);  // the first turn pings at once
  n.loop_alive(1'000'001);
  n.loop_alive(1'049'999);  // still inside half the interval
  EXPECT_EQ(n.pings(), 1u);
  n.loop_alive(1'050'000);
  EXPECT_EQ(n.pings(), 2u);
  ::unsetenv("NOTIFY_SOCKET");  // sd_notify reads it at each send
  EXPECT_EQ(sock.next(), "WATCHDOG=1");
  EXPECT_EQ(sock.next(), "WATCHDOG=1");
  EXPECT_EQ(sock.next(0), "");
}

}  // namespace glovebridge::bridge
