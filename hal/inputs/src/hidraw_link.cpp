#include "glovebridge/hal/inputs/hidraw_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "glovebridge/hal/inputs/fivedt_usb.hpp"
#include "glovebridge/hal/inputs/hidraw_lookup.hpp"
#include "glovebridge/hal/number_text.hpp"

namespace glovebridge::hal::inputs {

HidrawLink::HidrawLink(HidrawLinkOptions options) : opt_(std::move(options)) {}

HidrawLink::~HidrawLink() { close(); }

bool HidrawLink::open(std::string& why) {
  close();
  std::string path = opt_.device;
  open_product_ = opt_.product;
  if (path.empty()) {
    auto nodes = find_hidraw(opt_.sysfs_root, opt_.dev_root, opt_.vendor, opt_.product);
    if (opt_.hand) {
      const std::size_t all = nodes.size();
      std::erase_if(nodes,
                    [&](const HidrawNode& n) { return product_hand(n.product) != *opt_.hand; });
      if (nodes.empty() && all > 0) {
        why = "no " + std::string(core::hand_name(*opt_.hand)) +
              "-hand 5DT glove (only the other hand's is plugged in)";
        return false;
      }
    }
    if (nodes.empty()) {
      why = "no hidraw node with vendor ";
      append_hex(why, opt_.vendor);
      why += " under " + opt_.sysfs_root + "/class/hidraw";
      return false;
    }
    path = nodes.front().dev_path;
    open_product_ = nodes.front().product;
  }
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    why = path + ": " + std::strerror(errno);
    return false;
  }
  fd_ = fd;
  open_path_ = path;
  return true;
}

void HidrawLink::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

UsbReportLink::Status HidrawLink::read_report(std::uint8_t* buf, std::size_t cap, std::size_t& len,
                                              int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  int r = ::poll(&p, 1, timeout_ms);
  if (r < 0) return errno == EINTR ? Status::timeout : Status::gone;
  if (r == 0) return Status::timeout;
  if (p.revents & POLLIN) {
    ssize_t n = ::read(fd_, buf, cap);
    if (n > 0) {
      len = static_cast<std::size_t>(n);
      return Status::report;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return Status::timeout;
    // n == 0 (a FIFO stand-in whose writer closed) or ENODEV/EIO (hidraw after
    // an unplug): the device is gone either way.
    return Status::gone;
  }
  // POLLHUP/POLLERR without data: the kernel's way of saying "unplugged".
  return Status::gone;
}

std::string HidrawLink::describe() const {
  if (fd_ >= 0) return "hidraw " + open_path_;
  if (!opt_.device.empty()) return "hidraw " + opt_.device + " (closed)";
  return "hidraw lookup under " + opt_.sysfs_root + " (not connected)";
}

}  // namespace glovebridge::hal::inputs
