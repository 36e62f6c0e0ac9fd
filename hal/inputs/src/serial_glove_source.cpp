#include "glovebridge/hal/inputs/serial_glove_source.hpp"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>
#include <utility>

#include "glovebridge/hal/inputs/serial_port.hpp"
#include "glovebridge/hal/serial_speed.hpp"

namespace glovebridge::hal::inputs {
namespace {

constexpr std::uint64_t kPollResendUs = 200000;  // poll mode: re-ask after 200 ms

std::uint64_t ms_to_us(int ms) { return static_cast<std::uint64_t>(std::max(ms, 0)) * 1000u; }

}  // namespace

std::optional<Dg5Info> parse_dg5_info(const std::uint8_t (&b)[kDg5InfoSize]) {
  if (b[0] != 'B' || b[1] != 'R') return std::nullopt;
  Dg5Info info;
  info.version_major = b[2];
  info.version_minor = b[3];
  // VRPN tests these with '|', which is always true; the bits meant are these.
  info.right_hand = (b[4] & 0x01) != 0;
  info.pitch_roll = (b[5] & 0x10) != 0;
  for (std::size_t i = 16; i < kDg5InfoSize && b[i] != 0; ++i) {
    const char c = static_cast<char>(b[i]);
    info.name += (c >= 0x20 && c < 0x7f) ? c : '?';
  }
  return info;
}

SerialGloveSource::SerialGloveSource(PacketLayout layout, SerialSourceOptions options,
                                     const Clock* clock)
    : framer_(std::move(layout)), opt_(std::move(options)), clock_(clock ? clock : &own_clock_) {
  if (opt_.baud == 0) opt_.baud = framer_.layout().baud;
  framer_.set_left_glove(opt_.hand == core::Hand::left);
  if (!is_standard_baud(opt_.baud))
    throw std::invalid_argument("unsupported baud rate " + std::to_string(opt_.baud));
}

SerialGloveSource::~SerialGloveSource() { close_port(); }

void SerialGloveSource::close_port() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  state_ = State::closed;
}

bool SerialGloveSource::input_waiting() const {
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, 0) > 0 && (p.revents & POLLIN) != 0;
}

void SerialGloveSource::send(char c) {
  // One byte to a non-blocking fd: it goes or the line is dead (seen on read).
  [[maybe_unused]] ssize_t n = ::write(fd_, &c, 1);
}

void SerialGloveSource::start_handshake(std::uint64_t now) {
  tcflush(fd_, TCIFLUSH);
  framer_.clear();
  info_len_ = 0;
  send('A');
  state_ = State::wait_reset;
  state_since_us_ = now;
}

void SerialGloveSource::consume_handshake(const std::uint8_t* data, std::size_t n,
                                          std::uint64_t now) {
  std::size_t i = 0;
  if (state_ == State::wait_reset) {
    while (i < n && data[i] != 'U') ++i;  // stray stream bytes before the answer
    if (i == n) return;
    ++i;
    send('G');
    state_ = State::wait_info;
    state_since_us_ = now;
    info_len_ = 0;
  }
  if (state_ == State::wait_info) {
    for (; i < n && info_len_ < kDg5InfoSize; ++i) {
      if (info_len_ == 0 && data[i] != 'B') continue;
      info_buf_[info_len_++] = data[i];
    }
    if (info_len_ < kDg5InfoSize) return;
    info_ = parse_dg5_info(info_buf_);
    if (!info_) {
      ++counters_.handshake_failures;
      last_error_ = "info block does not start with \"BR\"";
      start_handshake(now);
      return;
    }
    ++counters_.handshakes;
    framer_.set_left_glove(!info_->right_hand);  // the glove knows best
    send(opt_.poll_mode ? 'C' : 'D');
    state_ = State::streaming;
    state_since_us_ = now;
    last_packet_us_ = now;
    if (i < n) framer_.push(data + i, n - i);
  }
}

bool SerialGloveSource::open_when_due(std::uint64_t now) {
  if (fd_ >= 0) return true;
  if (now < next_retry_us_) return false;
  next_retry_us_ = now + ms_to_us(opt_.retry_ms);
  fd_ = open_serial(opt_.device, opt_.baud, last_error_);
  if (fd_ < 0) return false;
  ++counters_.opens;
  last_error_.clear();
  delivered_ = false;
  framer_.clear();
  if (framer_.layout().command_protocol) {
    start_handshake(now);
  } else {
    state_ = State::streaming;
    last_packet_us_ = now;
  }
  return true;
}

std::optional<ReadResult> SerialGloveSource::check_deadlines(std::uint64_t now) {
  // A deadline only counts when nothing is waiting on the line: a caller that
  // was late (a busy machine, a slow sink) must not turn bytes the glove sent
  // in time into a handshake failure or a lost glove.
  const bool handshake_late = (state_ == State::wait_reset || state_ == State::wait_info) &&
                              now - state_since_us_ >= ms_to_us(opt_.handshake_timeout_ms);
  const bool silent =
      state_ == State::streaming && now - last_packet_us_ >= ms_to_us(opt_.silence_ms);
  const bool expired = (handshake_late || silent) && !input_waiting();
  if (handshake_late && expired) {
    ++counters_.handshake_failures;
    last_error_ =
        state_ == State::wait_reset ? "no 'U' after reset 'A'" : "no info block after 'G'";
    start_handshake(now);
  }
  if (state_ != State::streaming) return std::nullopt;
  if (silent && expired)
    return give_up_port("no good packet for " + std::to_string(opt_.silence_ms) + " ms", now);
  if (opt_.poll_mode && framer_.layout().command_protocol &&
      now - last_packet_us_ >= kPollResendUs && now - state_since_us_ >= kPollResendUs) {
    send('C');
    state_since_us_ = now;
  }
  return std::nullopt;
}

SerialGloveSource::Wait SerialGloveSource::take_bytes(std::uint64_t deadline, std::uint64_t now) {
  const int wait = now >= deadline ? 0 : static_cast<int>((deadline - now + 999) / 1000);
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, std::min(wait, 50));  // wake now and then for the deadlines
  if (r > 0 && (p.revents & POLLIN)) {
    std::uint8_t buf[256];
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) {
      const auto un = static_cast<std::size_t>(n);
      if (state_ == State::streaming)
        framer_.push(buf, un);
      else
        consume_handshake(buf, un, clock_->now_us());
      return Wait::bytes;
    }
    return n == 0 || (errno != EAGAIN && errno != EINTR) ? Wait::gone : Wait::nothing;
  }
  if (r > 0) return Wait::gone;  // POLLHUP / POLLERR: the adapter or the PTY went away
  return r < 0 && errno != EINTR ? Wait::gone : Wait::nothing;
}

ReadResult SerialGloveSource::read(RawFrame& out, int timeout_ms) {
  const std::uint64_t deadline = clock_->now_us() + ms_to_us(timeout_ms);
  for (;;) {
    const std::uint64_t now = clock_->now_us();
    if (state_ == State::streaming && framer_.next(out)) {
      out.t_us = now;
      last_packet_us_ = now;
      delivered_ = true;
      ++frames_;
      if (opt_.poll_mode && framer_.layout().command_protocol) send('C');
      return ReadResult::frame;
    }
    if (!open_when_due(now)) {
      const std::uint64_t until = std::min(deadline, next_retry_us_);
      if (until > now) ::poll(nullptr, 0, static_cast<int>((until - now + 999) / 1000));
      return ReadResult::timeout;
    }
    if (const auto given_up = check_deadlines(now)) return *given_up;
    const Wait w = take_bytes(deadline, now);
    if (w == Wait::bytes) continue;  // try to frame what came before looking at the clock
    const std::uint64_t after = clock_->now_us();
    if (w == Wait::gone) return give_up_port(opt_.device + ": hung up", after);
    if (after >= deadline) return ReadResult::timeout;
  }
}

ReadResult SerialGloveSource::give_up_port(std::string why, std::uint64_t now) {
  last_error_ = std::move(why);
  const bool was_delivering = delivered_;
  close_port();
  next_retry_us_ = now + ms_to_us(opt_.retry_ms);
  if (!was_delivering) return ReadResult::timeout;
  ++losses_;
  return ReadResult::lost;
}

std::string SerialGloveSource::notice() const {
  std::string n = framer_.checksum_note();
  // The board's hand (right when hand= is not said) against the glove's own.
  const core::Hand board = opt_.hand.value_or(core::Hand::right);
  if (info_ && (board == core::Hand::left) == info_->right_hand) {
    const char* glove = info_->right_hand ? "right" : "left";
    if (!n.empty()) n += "; ";
    n += std::string("the glove says it is a ") + glove + " glove but this source is the " +
         core::hand_name(board) +
         " hand's: its fingers are read as the glove says, its poses go out as the " +
         core::hand_name(board) + " hand's (say hand=" + glove + " on the source line)";
  }
  return n;
}

SourceStats SerialGloveSource::stats() const {
  const FramerStats& f = framer_.stats();
  SourceStats s;
  s.frames = frames_;
  s.malformed = f.checksum_failures + f.check_failures;
  s.resyncs = f.resyncs;
  s.losses = losses_;
  return s;
}

std::string SerialGloveSource::describe() const {
  const PacketLayout& l = framer_.layout();
  std::string s =
      "5DT serial " + l.model + " on " + opt_.device + " at " + std::to_string(opt_.baud) + " baud";
  if (!l.verified) s += " (layout unverified)";
  if (info_)
    s += ", glove \"" + info_->name + "\" v" + std::to_string(info_->version_major) + "." +
         std::to_string(info_->version_minor) + (info_->right_hand ? " right" : " left");
  return s;
}

}  // namespace glovebridge::hal::inputs
