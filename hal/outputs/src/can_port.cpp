#include "glovebridge/hal/outputs/can_port.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "glovebridge/hal/outputs/candump.hpp"
#include "glovebridge/hal/outputs/fd_writer.hpp"

namespace glovebridge::hal::outputs {

std::size_t to_kernel_frame(const CanFrame& f, std::uint8_t* out) {
  canid_t id = f.extended ? ((f.id & CAN_EFF_MASK) | CAN_EFF_FLAG) : (f.id & CAN_SFF_MASK);
  if (f.fd) {
    canfd_frame k{};
    k.can_id = id;
    k.len = f.len;
    k.flags = f.brs ? CANFD_BRS : 0;
    std::memcpy(k.data, f.data.data(), f.len);
    std::memcpy(out, &k, sizeof k);
    return CANFD_MTU;
  }
  can_frame k{};
  k.can_id = id;
  k.can_dlc = f.len;
  std::memcpy(k.data, f.data.data(), f.len > 8 ? 8 : f.len);
  std::memcpy(out, &k, sizeof k);
  return CAN_MTU;
}

bool from_kernel_frame(const std::uint8_t* in, std::size_t n, CanFrame& out) {
  out = CanFrame{};
  canid_t id = 0;
  if (n == CANFD_MTU) {
    canfd_frame k;
    std::memcpy(&k, in, sizeof k);
    if (k.len > 64) return false;
    id = k.can_id;
    out.fd = true;
    out.brs = (k.flags & CANFD_BRS) != 0;
    out.len = k.len;
    std::memcpy(out.data.data(), k.data, k.len);
  } else if (n == CAN_MTU) {
    can_frame k;
    std::memcpy(&k, in, sizeof k);
    if (k.can_dlc > 8) return false;
    id = k.can_id;
    out.len = k.can_dlc;
    std::memcpy(out.data.data(), k.data, k.can_dlc);
  } else {
    return false;
  }
  if ((id & (CAN_RTR_FLAG | CAN_ERR_FLAG)) != 0) return false;  // not a data frame
  out.extended = (id & CAN_EFF_FLAG) != 0;
  out.id = out.extended ? (id & CAN_EFF_MASK) : (id & CAN_SFF_MASK);
  return true;
}

namespace {

// Writes kernel frame records to a descriptor: a CAN_RAW socket, or in tests a
// socketpair, which gives the same EAGAIN when its queue is full.
class FdCanPort : public CanPort {
 public:
  FdCanPort(std::string name, int fd) : name_(std::move(name)), out_(fd) {}
  int open() override { return out_.is_open() ? 0 : EBADF; }
  int send(const CanFrame& frame) override {
    if (!out_.is_open()) return ENODEV;
    std::uint8_t buf[CANFD_MTU];
    return out_.write_whole(buf, to_kernel_frame(frame, buf));
  }
  std::string describe() const override { return name_; }

 protected:
  std::string name_;
  FdWriter out_;
};

class SocketCanPort final : public FdCanPort {
 public:
  SocketCanPort(std::string iface, bool fd_frames)
      : FdCanPort("socketcan:" + iface, -1), iface_(std::move(iface)), fd_frames_(fd_frames) {}

  int open() override {
    if (out_.is_open()) return 0;
    if (iface_.size() >= IFNAMSIZ) return ENAMETOOLONG;
    const int s = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
    if (s < 0) return errno;  // EAFNOSUPPORT: this kernel has no CAN
    auto give_up = [&](int err) {
      ::close(s);
      return err;
    };
    // A sink only sends: an empty filter list keeps the receive queue empty.
    if (::setsockopt(s, SOL_CAN_RAW, CAN_RAW_FILTER, nullptr, 0) != 0) return give_up(errno);
    ifreq ifr{};
    std::memcpy(ifr.ifr_name, iface_.c_str(), iface_.size() + 1);
    if (::ioctl(s, SIOCGIFINDEX, &ifr) != 0) return give_up(errno);  // ENODEV: no such iface
    const int ifindex = ifr.ifr_ifindex;
    if (fd_frames_) {
      if (::ioctl(s, SIOCGIFMTU, &ifr) != 0) return give_up(errno);
      if (ifr.ifr_mtu != static_cast<int>(CANFD_MTU)) return give_up(EMSGSIZE);
      const int on = 1;
      if (::setsockopt(s, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) {
        return give_up(errno);
      }
    }
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifindex;
    if (::bind(s, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
      return give_up(errno);
    }
    out_.adopt(s);
    return 0;
  }

 private:
  std::string iface_;
  bool fd_frames_;
};

class CandumpLogPort final : public CanPort {
 public:
  CandumpLogPort(std::string path, std::string iface, const Clock& clock)
      : path_(std::move(path)), iface_(std::move(iface)), writer_(iface_), clock_(clock) {
    line_.resize(candump_room(iface_.size()) + 1);  // the longest line and its newline
  }
  int open() override {
    if (out_.is_open()) return 0;
    const int fd =
        ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC | O_NONBLOCK, 0644);
    if (fd < 0) return errno;
    out_.adopt(fd);
    return 0;
  }
  int send(const CanFrame& frame) override {
    if (!out_.is_open()) {
      if (const int rc = open(); rc != 0) return rc;
    }
    // One write per line with O_APPEND: concurrent readers never see half a line.
    char* end = writer_.write(line_.data(), clock_.now_us(), frame);
    *end++ = '\n';
    return out_.write_whole(line_.data(), static_cast<std::size_t>(end - line_.data()));
  }
  std::string describe() const override { return "candump log " + path_ + " (" + iface_ + ")"; }

 private:
  std::string path_, iface_;
  std::vector<char> line_;  // room for the longest line, allocated once
  CandumpLineWriter writer_;
  const Clock& clock_;
  FdWriter out_;
};

}  // namespace

std::unique_ptr<CanPort> make_socketcan_port(const std::string& iface, bool fd_frames) {
  return std::make_unique<SocketCanPort>(iface, fd_frames);
}
std::unique_ptr<CanPort> make_fd_can_port(int fd, const std::string& name) {
  return std::make_unique<FdCanPort>(name, fd);
}
std::unique_ptr<CanPort> make_candump_log_port(const std::string& path, const std::string& iface,
                                               const Clock& clock) {
  return std::make_unique<CandumpLogPort>(path, iface, clock);
}

}  // namespace glovebridge::hal::outputs
