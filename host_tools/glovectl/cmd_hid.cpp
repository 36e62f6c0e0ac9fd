// glovectl hid: read the glovebridge HID device from the PC side, decode its
// reports, print angles (or JSON lines), and check its report descriptor
// against the one the project documents (docs/HID.md).
//
//   glovectl hid [--vid 0x1d6b --pid 0x0104 [--hand left] | --device /dev/hidrawN] [--json]
//   [--curl]
//                [--count N] [--timeout-ms MS] [--no-descriptor-check]
//   glovectl hid --file reports.bin       # the simulator's hid-file stand-in
//   glovectl hid --socket /tmp/hid.sock   # bind and read the hid-file socket stand-in
//   glovectl hid --check-descriptor FILE  # only compare a descriptor dump (e.g. sysfs)
//
// Exit codes: 0 ok; 1 device not found / cannot read; 3 descriptor differs;
// 4 no report arrived within --timeout-ms.
#include <fcntl.h>
#include <hidapi/hidapi.h>
#include <linux/hidraw.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <vector>

#include "glovebridge/hal/outputs/hid_report.hpp"
#include "pose_print.hpp"

namespace glovebridge::glovectl {
namespace {

namespace hid = hal::outputs::hid;

constexpr int kExitNoDevice = 1;
constexpr int kExitDescriptor = 3;
constexpr int kExitTimeout = 4;

struct HidArgs {
  std::uint16_t vid = hid::kDefaultVendorId;
  std::uint16_t pid = hid::kDefaultProductId;
  std::string device, file, socket, descriptor_file;
  std::string hand;  // "right" / "left": that hand's interface of a two-glove gadget
  bool curl = false, no_descriptor_check = false;
  PrintOptions print;
};

// Prints one report; returns false for a malformed one (reported on stderr).
struct Printer {
  const HidArgs& a;
  std::uint64_t reports = 0, poses = 0, malformed = 0;

  bool take(std::span<const std::uint8_t> r, const std::string& where) {
    ++reports;
    const auto d = hid::decode_report(r);
    if (const auto* e = std::get_if<hid::DecodeError>(&d)) {
      ++malformed;
      std::cerr << "glovectl hid: " << where << ": byte " << e->offset << ": " << e->what
                << " (skipped)\n";
      return false;
    }
    if (const auto* p = std::get_if<hid::DecodedPose>(&d)) {
      ++poses;
      const auto pp = printable(*p);
      std::cout << a.print.line(pp) << "\n";
    } else if (a.curl) {
      const auto& c = std::get<hid::DecodedCurl>(d);
      if (a.print.json) {
        std::cout << "{\"source\":\"hid\",\"hand\":\"" << core::hand_name(c.hand)
                  << "\",\"joystick_curl\":[" << c.curl[0] << ',' << c.curl[1] << ',' << c.curl[2]
                  << ',' << c.curl[3] << ',' << c.curl[4] << "],\"buttons\":" << c.buttons
                  << ",\"gesture\":" << hid::five_dt_number(c.buttons) << "}\n";
      } else {
        std::cout << (c.hand == core::Hand::left ? "left hand " : "") << "joystick curl "
                  << c.curl[0] << ' ' << c.curl[1] << ' ' << c.curl[2] << ' ' << c.curl[3] << ' '
                  << c.curl[4] << " buttons 0x" << std::hex << c.buttons << std::dec << " gesture "
                  << hid::five_dt_number(c.buttons) << "\n";
      }
    }
    std::cout.flush();
    return true;
  }
  bool done() const { return a.print.enough(poses); }
};

int check_descriptor(std::span<const std::uint8_t> got, const std::string& where, bool warn_only) {
  // One glove (right or left) or two: the project's three descriptors.
  for (const auto& [hands, name] : {std::pair{hid::kRightHand, "one glove, right hand"},
                                    std::pair{hid::kLeftHand, "one glove, left hand"},
                                    std::pair{hid::kBothHands, "two gloves"}}) {
    if (!hid::compare_descriptor(got, hands)) {
      std::cerr << "glovectl hid: " << where << ": report descriptor matches (" << got.size()
                << " bytes, " << name << ")\n";
      return 0;
    }
  }
  // Said against the descriptor of the same length, else the one-glove one.
  const auto hands = got.size() == hid::report_descriptor(hid::kBothHands).size() ? hid::kBothHands
                                                                                  : hid::kRightHand;
  std::cerr << "glovectl hid: " << where << ": report descriptor differs from the project's: "
            << *hid::compare_descriptor(got, hands) << "\n";
  return warn_only ? 0 : kExitDescriptor;
}

// The hidraw node's report descriptor (hidapi 0.13 has no call for it).
bool read_hidraw_descriptor(const std::string& path, std::vector<std::uint8_t>& out,
                            std::string& error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = std::strerror(errno);
    return false;
  }
  int size = 0;
  hidraw_report_descriptor d{};
  const bool ok = ::ioctl(fd, HIDIOCGRDESCSIZE, &size) == 0 && size > 0 &&
                  size <= HID_MAX_DESCRIPTOR_SIZE &&
                  (d.size = static_cast<std::uint32_t>(size), ::ioctl(fd, HIDIOCGRDESC, &d) == 0);
  if (!ok) error = std::strerror(errno);
  ::close(fd);
  if (ok) out.assign(d.value, d.value + d.size);
  return ok;
}

int run_file(const HidArgs& a) {
  std::ifstream in(a.file, std::ios::binary);
  if (!in) {
    std::cerr << "glovectl hid: cannot open " << a.file << "\n";
    return kExitNoDevice;
  }
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  Printer pr{a};
  std::size_t at = 0;
  while (at < bytes.size() && !pr.done()) {
    const std::size_t n = hid::report_size(bytes[at]);
    if (n == 0 || at + n > bytes.size()) {
      // Lost framing: skip one byte and look for the next report id.
      ++pr.malformed;
      std::cerr << "glovectl hid: " << a.file << ": byte " << at << ": "
                << (n == 0 ? "unknown report id " + std::to_string(bytes[at])
                           : std::string("truncated report"))
                << " (skipped)\n";
      ++at;
      continue;
    }
    pr.take(std::span(bytes).subspan(at, n), a.file + " byte " + std::to_string(at));
    at += n;
  }
  std::cerr << "glovectl hid: " << pr.poses << " poses, " << pr.malformed << " malformed\n";
  return 0;
}

int run_socket(const HidArgs& a) {
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (a.socket.size() >= sizeof addr.sun_path) {
    std::cerr << "glovectl hid: socket path too long\n";
    return kExitNoDevice;
  }
  std::memcpy(addr.sun_path, a.socket.c_str(), a.socket.size() + 1);
  ::unlink(a.socket.c_str());
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    std::cerr << "glovectl hid: cannot bind " << a.socket << ": " << std::strerror(errno) << "\n";
    return kExitNoDevice;
  }
  Printer pr{a};
  std::uint8_t buf[256];
  while (!pr.done()) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, a.print.timeout_ms) <= 0) break;
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    pr.take(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)), a.socket);
  }
  ::close(fd);
  ::unlink(a.socket.c_str());
  return pr.poses == 0 ? kExitTimeout : 0;
}

int run_device(const HidArgs& a) {
  if (hid_init() != 0) {
    std::cerr << "glovectl hid: hidapi failed to initialise\n";
    return kExitNoDevice;
  }
  std::string path = a.device;
  if (path.empty()) {
    // A two-glove gadget has an interface per hand: --hand picks by the
    // descriptor (reports 1-2 right, 3-4 left); otherwise the first.
    hid_device_info* list = hid_enumerate(a.vid, a.pid);
    for (hid_device_info* d = list; d != nullptr && path.empty(); d = d->next) {
      std::vector<std::uint8_t> desc;
      std::string ignored;
      const auto want = a.hand == "left" ? hid::kLeftHand : hid::kRightHand;
      if (a.hand.empty() ||
          (read_hidraw_descriptor(d->path, desc, ignored) && !hid::compare_descriptor(desc, want)))
        path = d->path;
    }
    hid_free_enumeration(list);
    if (path.empty()) {
      char id[32];
      std::snprintf(id, sizeof id, "%04x:%04x", a.vid, a.pid);
      std::cerr << "glovectl hid: no HID device " << id
                << (a.hand.empty() ? std::string() : " with the " + a.hand + " hand's interface")
                << " found\n";
      hid_exit();
      return kExitNoDevice;
    }
  }
  std::vector<std::uint8_t> desc;
  std::string err;
  if (read_hidraw_descriptor(path, desc, err)) {
    if (const int rc = check_descriptor(desc, path, a.no_descriptor_check); rc != 0) {
      hid_exit();
      return rc;
    }
  } else {
    std::cerr << "glovectl hid: " << path << ": cannot read the report descriptor: " << err << "\n";
    if (!a.no_descriptor_check) {
      hid_exit();
      return kExitNoDevice;
    }
  }
  hid_device* dev = hid_open_path(path.c_str());
  if (dev == nullptr) {
    std::cerr << "glovectl hid: cannot open " << path << "\n";
    hid_exit();
    return kExitNoDevice;
  }
  Printer pr{a};
  std::uint8_t buf[hid::kMaxReportSize + 8];
  int rc = 0;
  while (!pr.done()) {
    const int n = hid_read_timeout(dev, buf, sizeof buf, a.print.timeout_ms);
    if (n < 0) {
      std::cerr << "glovectl hid: " << path << ": read failed (device unplugged?)\n";
      rc = kExitNoDevice;
      break;
    }
    if (n == 0) {
      if (pr.poses == 0) rc = kExitTimeout;
      break;
    }
    pr.take(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)), path);
  }
  hid_close(dev);
  hid_exit();
  return rc;
}

int run(const HidArgs& a) {
  if (!a.descriptor_file.empty()) {
    std::ifstream in(a.descriptor_file, std::ios::binary);
    if (!in) {
      std::cerr << "glovectl hid: cannot open " << a.descriptor_file << "\n";
      return kExitNoDevice;
    }
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
    return check_descriptor(bytes, a.descriptor_file, false);
  }
  if (!a.file.empty()) return run_file(a);
  if (!a.socket.empty()) return run_socket(a);
  return run_device(a);
}

}  // namespace

void add_hid_command(CLI::App& app) {
  auto args = std::make_shared<HidArgs>();
  CLI::App* cmd = app.add_subcommand("hid", "Read and decode the glovebridge USB HID device");
  cmd->add_option("--vid", args->vid, "USB vendor id to look for (default 0x1d6b)");
  cmd->add_option("--pid", args->pid, "USB product id to look for (default 0x0104)");
  auto* dev = cmd->add_option("--device", args->device, "a hidraw node, e.g. /dev/hidraw0");
  auto* file = cmd->add_option("--file", args->file, "read reports from a hid-file stand-in file");
  auto* sock =
      cmd->add_option("--socket", args->socket, "bind this Unix datagram socket and read from it");
  auto* desc = cmd->add_option("--check-descriptor", args->descriptor_file,
                               "only compare a descriptor dump with the project's");
  dev->excludes(file, sock, desc);
  file->excludes(sock, desc);
  sock->excludes(desc);
  cmd->add_option("--hand", args->hand,
                  "a two-glove gadget: read this hand's interface (default: the first found)")
      ->check(CLI::IsMember({"right", "left"}));
  cmd->add_flag("--curl", args->curl, "also print the joystick (curl) reports");
  add_print_options(cmd, args->print, "give up after this long without a report");
  cmd->add_flag("--no-descriptor-check", args->no_descriptor_check,
                "warn only when the device's descriptor differs");
  cmd->callback([args] {
    if (const int rc = run(*args); rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace glovebridge::glovectl
