// glovectl can: decode glovebridge frames live from a SocketCAN interface, or
// from candump log lines on standard input (`candump -L can0 | glovectl can`,
// or a can-log stand-in file).
//
//   glovectl can [--iface can0] [--base 0x300] [--extended] [--json] [--count N]
//                [--timeout-ms MS]
//
// Malformed lines or frames are reported on stderr (line and column, or byte)
// and skipped; the final counts go to stderr as one JSON line.
// Exit codes: 0 ok; 1 cannot open the interface; 4 no pose within --timeout-ms (live).
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "glovebridge/hal/outputs/can_codec.hpp"
#include "glovebridge/hal/outputs/can_port.hpp"
#include "glovebridge/hal/outputs/candump.hpp"
#include "pose_print.hpp"

namespace glovebridge::glovectl {
namespace {

constexpr int kExitNoInterface = 1;
constexpr int kExitTimeout = 4;

struct CanArgs {
  std::string iface;
  std::uint32_t base = hal::outputs::can::kDefaultBaseId;
  std::optional<std::uint32_t> left_base;  // default: base + 0x10, as the sink's
  std::string hand = "right";
  bool extended = false;
  PrintOptions print;
};

struct Run {
  const CanArgs& a;
  hal::outputs::can::Decoder dec;
  std::uint64_t bad_lines = 0;

  // Returns true when --count poses have been printed.
  bool take(const hal::outputs::CanFrame& f, const std::string& where) {
    std::string err;
    const auto p = dec.feed(f, &err);
    if (!err.empty()) std::cerr << "glovectl can: " << where << ": " << err << " (skipped)\n";
    if (!p) return false;
    const auto pp = printable(*p);
    std::cout << a.print.line(pp) << "\n";
    std::cout.flush();
    return a.print.enough(dec.stats().poses);
  }
  void summary() const {
    const auto& s = dec.stats();
    std::cerr << "{\"poses\":" << s.poses << ",\"incomplete\":" << s.incomplete
              << ",\"malformed\":" << s.malformed << ",\"foreign\":" << s.foreign
              << ",\"bad_lines\":" << bad_lines << "}\n";
  }
};

int run_stdin(Run& r) {
  std::string line;
  long n = 0;
  while (std::getline(std::cin, line)) {
    ++n;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty()) continue;
    hal::outputs::CandumpRecord rec;
    std::string err;
    if (!hal::outputs::parse_candump(line, rec, err)) {
      ++r.bad_lines;
      std::cerr << "glovectl can: stdin:" << n << ": " << err << " (skipped)\n";
      continue;
    }
    if (r.take(rec.frame, "stdin:" + std::to_string(n))) break;
  }
  r.summary();
  return 0;
}

int run_live(Run& r) {
  const CanArgs& a = r.a;
  const int s = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (s < 0) {
    std::cerr << "glovectl can: no SocketCAN on this kernel: " << std::strerror(errno) << "\n";
    return kExitNoInterface;
  }
  const int on = 1;
  ::setsockopt(s, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on);  // take FD frames too
  ifreq ifr{};
  if (a.iface.size() >= IFNAMSIZ) return kExitNoInterface;
  std::memcpy(ifr.ifr_name, a.iface.c_str(), a.iface.size() + 1);
  if (::ioctl(s, SIOCGIFINDEX, &ifr) != 0) {
    std::cerr << "glovectl can: " << a.iface << ": " << std::strerror(errno) << "\n";
    ::close(s);
    return kExitNoInterface;
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    std::cerr << "glovectl can: bind " << a.iface << ": " << std::strerror(errno) << "\n";
    ::close(s);
    return kExitNoInterface;
  }
  std::uint8_t buf[CANFD_MTU];
  int rc = 0;
  for (;;) {
    pollfd p{s, POLLIN, 0};
    if (::poll(&p, 1, a.print.timeout_ms) <= 0) {
      if (r.dec.stats().poses == 0) rc = kExitTimeout;
      break;
    }
    const ssize_t n = ::read(s, buf, sizeof buf);
    if (n < 0) {
      // ENETDOWN while the link is down: keep listening, it may come back.
      if (errno == ENETDOWN || errno == EAGAIN || errno == EINTR) continue;
      std::cerr << "glovectl can: " << a.iface << ": " << std::strerror(errno) << "\n";
      rc = kExitNoInterface;
      break;
    }
    hal::outputs::CanFrame f;
    if (!hal::outputs::from_kernel_frame(buf, static_cast<std::size_t>(n), f))
      continue;  // RTR/error
    if (r.take(f, a.iface)) break;
  }
  ::close(s);
  r.summary();
  return rc;
}

}  // namespace

void add_can_command(CLI::App& app) {
  auto args = std::make_shared<CanArgs>();
  CLI::App* cmd = app.add_subcommand(
      "can", "Decode glovebridge CAN frames live, or candump -L log lines from stdin");
  cmd->add_option("--iface", args->iface, "SocketCAN interface to listen on (default: stdin)");
  cmd->add_option("--base", args->base, "the right hand's base identifier (default 0x300)");
  cmd->add_option("--left-base", args->left_base,
                  "the left hand's base identifier (default: --base + 0x10, as the sink's)");
  cmd->add_option("--hand", args->hand, "whose frames to decode (a two-glove bus: one run each)")
      ->check(CLI::IsMember({"right", "left"}));
  cmd->add_flag("--extended", args->extended, "29-bit identifiers");
  add_print_options(cmd, args->print, "live: give up after this long without a frame");
  cmd->callback([args] {
    hal::outputs::can::Layout layout;
    layout.base_id = args->base;
    layout.left_base_id =
        args->left_base.value_or(hal::outputs::can::default_left_base(args->base, args->extended));
    layout.extended = args->extended;
    try {
      hal::outputs::can::check_layout(layout);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--base", e.what());
    }
    const core::Hand hand = args->hand == "left" ? core::Hand::left : core::Hand::right;
    Run r{*args, hal::outputs::can::Decoder(layout, hand)};
    const int rc = args->iface.empty() ? run_stdin(r) : run_live(r);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace glovebridge::glovectl
