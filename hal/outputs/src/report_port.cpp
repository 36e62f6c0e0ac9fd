#include "glovebridge/hal/outputs/report_port.hpp"

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "glovebridge/hal/outputs/fd_writer.hpp"

namespace glovebridge::hal::outputs {
namespace {

// Owns a descriptor and writes each report with one write(2): on /dev/hidgN one
// write is one report, on a datagram socket one datagram.
class FdPort : public ReportPort {
 public:
  FdPort(std::string name, int fd) : name_(std::move(name)), out_(fd) {}

  int write_report(std::span<const std::uint8_t> report) override {
    if (!out_.is_open()) {
      const int rc = open();
      if (rc != 0) return rc;
    }
    return out_.write_whole(report.data(), report.size());
  }
  int open() override { return out_.is_open() ? 0 : EBADF; }
  std::string describe() const override { return name_; }

 protected:
  std::string name_;
  FdWriter out_;
};

class PathPort final : public FdPort {
 public:
  PathPort(std::string path, bool append) : FdPort(path, -1), path_(path), append_(append) {}
  int open() override {
    if (out_.is_open()) return 0;
    const int flags = O_WRONLY | O_NONBLOCK | O_CLOEXEC | (append_ ? O_APPEND | O_CREAT : 0);
    const int fd = ::open(path_.c_str(), flags, 0644);
    if (fd < 0) return errno;
    out_.adopt(fd);
    return 0;
  }

 private:
  std::string path_;
  bool append_;
};

class SocketPort final : public FdPort {
 public:
  explicit SocketPort(std::string path) : FdPort("unix-dgram:" + path, -1), path_(path) {}
  int open() override {
    if (out_.is_open()) return 0;
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    if (path_.size() >= sizeof(addr.sun_path)) return ENAMETOOLONG;
    std::memcpy(addr.sun_path, path_.c_str(), path_.size() + 1);
    const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) return errno;
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
      const int err = errno;
      ::close(fd);
      return err;
    }
    out_.adopt(fd);
    return 0;
  }

 private:
  std::string path_;
};

}  // namespace

std::unique_ptr<ReportPort> make_path_report_port(const std::string& path, bool append) {
  return std::make_unique<PathPort>(path, append);
}
std::unique_ptr<ReportPort> make_socket_report_port(const std::string& path) {
  return std::make_unique<SocketPort>(path);
}
std::unique_ptr<ReportPort> make_fd_report_port(int fd, const std::string& name) {
  return std::make_unique<FdPort>(name, fd);
}

}  // namespace glovebridge::hal::outputs
