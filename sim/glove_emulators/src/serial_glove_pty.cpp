#include "glovebridge/sim/serial_glove_pty.hpp"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/raw_tty.hpp"

namespace glovebridge::sim {
namespace {

[[noreturn]] void sys_fail(const std::string& what) {
  throw std::system_error(errno, std::generic_category(), what);
}

}  // namespace

SerialModel parse_serial_model(const std::string& s) {
  if (s == "dg5") return SerialModel::dg5;
  if (s == "dg5-pad") return SerialModel::dg5_pad;
  if (s == "dg5-wireless") return SerialModel::dg5_wireless;
  if (s == "dg16") return SerialModel::dg16;
  throw std::invalid_argument("unknown serial glove model '" + s +
                              "' (dg5 dg5-pad dg5-wireless dg16)");
}

SerialGlovePty::SerialGlovePty(SerialGloveOptions options) : opt_(std::move(options)) {
  open_pty();
  // The streaming-only models talk from power-up.
  streaming_ = opt_.model == SerialModel::dg5_wireless || opt_.model == SerialModel::dg16;
  if (opt_.model == SerialModel::dg16) {
    // "<I", hardware version 1.2, right-hand bit, wired bit, one spare byte.
    write_raw({'<', 'I', 1, 2, static_cast<std::uint8_t>(opt_.right_hand ? 1 : 0), 1, 0});
  }
}

SerialGlovePty::~SerialGlovePty() {
  stop();
  remove_link();  // before the PTY goes, so the link never names a freed number
  close_pty();
}

void SerialGlovePty::remove_link() {
  if (!opt_.link.empty()) ::unlink(opt_.link.c_str());
}

void SerialGlovePty::open_pty() {
  int m = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (m < 0) sys_fail("posix_openpt");
  if (::grantpt(m) != 0 || ::unlockpt(m) != 0) {
    ::close(m);
    sys_fail("grantpt/unlockpt");
  }
  char name[128];
  if (::ptsname_r(m, name, sizeof name) != 0) {
    ::close(m);
    sys_fail("ptsname_r");
  }
  ::fcntl(m, F_SETFL, ::fcntl(m, F_GETFL) | O_NONBLOCK);
  int s = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (s < 0) {
    ::close(m);
    sys_fail(std::string("open ") + name);
  }
  // Raw from the start: no echo, no CR/LF mapping, no XON/XOFF eating bytes.
  hal::make_raw_tty(s);
  master_ = m;
  slave_keep_ = s;
  slave_ = name;
  if (!opt_.link.empty()) {
    // A new link under a temporary name, renamed over the old one: the link is
    // never missing and never half made while a source retries it.
    const std::string tmp = opt_.link + ".new";
    ::unlink(tmp.c_str());
    if (::symlink(slave_.c_str(), tmp.c_str()) != 0) sys_fail("symlink " + tmp);
    if (::rename(tmp.c_str(), opt_.link.c_str()) != 0) sys_fail("rename " + opt_.link);
  }
}

void SerialGlovePty::close_pty() {
  if (slave_keep_ >= 0) ::close(slave_keep_);
  if (master_ >= 0) ::close(master_);
  slave_keep_ = master_ = -1;
}

std::string SerialGlovePty::path() const { return opt_.link.empty() ? slave_path() : opt_.link; }

std::string SerialGlovePty::slave_path() const {
  std::lock_guard<std::mutex> lock(mu_);
  return slave_;
}

void SerialGlovePty::set_values(const std::array<std::uint16_t, 5>& v) {
  std::lock_guard<std::mutex> lock(mu_);
  values_ = v;
}

std::string SerialGlovePty::commands_seen() const {
  std::lock_guard<std::mutex> lock(mu_);
  return commands_;
}

std::vector<std::uint8_t> SerialGlovePty::packet(const std::array<std::uint16_t, 5>& v,
                                                 bool corrupt) const {
  std::vector<std::uint8_t> p;
  auto checksum = [&](std::size_t from, std::size_t to) {
    std::uint8_t c = 0;
    for (std::size_t i = from; i < to; ++i)
      c = opt_.checksum == SerialChecksum::xor8 ? static_cast<std::uint8_t>(c ^ p[i])
                                                : static_cast<std::uint8_t>(c + p[i]);
    return static_cast<std::uint8_t>(corrupt ? c + 1 : c);
  };
  switch (opt_.model) {
    case SerialModel::dg5:
    case SerialModel::dg5_pad:
    case SerialModel::dg5_wireless: {
      p.push_back(0x80);
      // A left DG5 sends its fingers little first (the layout's left_little_first).
      if (opt_.right_hand) {
        for (auto x : v) p.push_back(static_cast<std::uint8_t>(x));
      } else {
        for (auto x = v.rbegin(); x != v.rend(); ++x) p.push_back(static_cast<std::uint8_t>(*x));
      }
      p.push_back(128);  // pitch: level
      p.push_back(128);  // roll: level
      p.push_back(checksum(0, 8));
      if (opt_.model == SerialModel::dg5_pad) p.push_back(0x55);
      if (opt_.model == SerialModel::dg5_wireless) p.push_back(opt_.right_hand ? 0x01 : 0x40);
      break;
    }
    case SerialModel::dg16: {
      p = {'<', 'D'};
      for (int s = 0; s < 16; ++s) {
        // Sensors 0, 3, 6, 9, 12 are the fingers; the rest follow at half value.
        const int finger = s / 3;
        std::uint16_t w =
            (s % 3 == 0 && finger < 5)
                ? v[static_cast<std::size_t>(finger)]
                : static_cast<std::uint16_t>(v[static_cast<std::size_t>(std::min(finger, 4))] / 2);
        p.push_back(static_cast<std::uint8_t>(w >> 8));
        p.push_back(static_cast<std::uint8_t>(w & 0xFF));
      }
      p.push_back(checksum(2, 34));
      p.push_back('>');
      break;
    }
  }
  return p;
}

std::vector<std::uint8_t> SerialGlovePty::info_block() const {
  std::vector<std::uint8_t> b(32, 0);
  b[0] = 'B';
  b[1] = 'R';
  b[2] = 1;  // version 1.2
  b[3] = 2;
  b[4] = opt_.right_hand ? 0x01 : 0x00;
  b[5] = 0x10;  // pitch and roll present
  for (std::size_t i = 0; i < opt_.name.size() && i < 15; ++i)
    b[16 + i] = static_cast<std::uint8_t>(opt_.name[i]);
  return b;
}

void SerialGlovePty::write_locked(const std::vector<std::uint8_t>& b) {
  if (master_ < 0) return;
  std::size_t done = 0;
  // A PTY holds a few kB; if the source is not reading, later bytes are lost,
  // as they would be on a real line with nobody listening.
  while (done < b.size()) {
    ssize_t n = ::write(master_, b.data() + done, b.size() - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
}

void SerialGlovePty::write_raw(const std::vector<std::uint8_t>& bytes) {
  std::lock_guard<std::mutex> lock(mu_);
  write_locked(bytes);
}

void SerialGlovePty::pump(std::uint64_t now_us) {
  std::lock_guard<std::mutex> lock(mu_);
  if (master_ < 0) return;
  std::uint8_t in[64];
  ssize_t n;
  const bool commands = opt_.model == SerialModel::dg5 || opt_.model == SerialModel::dg5_pad;
  while ((n = ::read(master_, in, sizeof in)) > 0) {
    for (ssize_t i = 0; i < n; ++i) {
      const char c = static_cast<char>(in[i]);
      commands_ += c;
      if (!commands) continue;  // wireless and DG16 ignore the host
      switch (c) {
        case 'A':
          streaming_ = false;
          write_locked({'U'});
          break;
        case 'G':
          write_locked(info_block());
          break;
        case 'C':
          write_locked(packet(values_));
          ++sent_;
          break;
        case 'D':
          streaming_ = true;
          next_due_us_ = now_us;
          break;
        default:
          break;
      }
    }
  }
  if (!streaming_) return;
  const auto period = static_cast<std::uint64_t>(1e6 / opt_.rate_hz);
  // After a stall (or at the start) send one packet now rather than a burst.
  if (next_due_us_ == 0 || next_due_us_ + 10 * period < now_us) next_due_us_ = now_us;
  while (next_due_us_ <= now_us) {
    write_locked(packet(values_));
    ++sent_;
    if (opt_.model == SerialModel::dg16 && opt_.info_every > 0 &&
        sent_ % static_cast<std::uint64_t>(opt_.info_every) == 0)
      write_locked({'<', 'I', 1, 2, static_cast<std::uint8_t>(opt_.right_hand ? 1 : 0), 1, 0});
    next_due_us_ += period;
  }
}

void SerialGlovePty::start() {
  if (run_) return;
  run_ = true;
  thread_ = std::thread([this] {
    const hal::MonotonicClock clock;
    while (run_) {
      pump(clock.now_us());
      ::poll(nullptr, 0, 1);
    }
  });
}

void SerialGlovePty::stop() {
  run_ = false;
  if (thread_.joinable()) thread_.join();
}

void SerialGlovePty::unplug() {
  std::lock_guard<std::mutex> lock(mu_);
  // udev removes a /dev/serial/by-id link when its adapter goes; so does this.
  // A dangling link would name a freed PTY number, which the kernel gives to
  // the next PTY opened on the machine (another test's glove, run in
  // parallel): the source would then talk to that glove, and reset it.
  remove_link();
  close_pty();
  streaming_ = false;
}

void SerialGlovePty::replug() {
  std::lock_guard<std::mutex> lock(mu_);
  close_pty();
  open_pty();
  streaming_ = opt_.model == SerialModel::dg5_wireless || opt_.model == SerialModel::dg16;
  next_due_us_ = 0;
}

}  // namespace glovebridge::sim
