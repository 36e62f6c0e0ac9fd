#include "glovebridge/hal/outputs/opengloves_sink.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "glovebridge/hal/number_text.hpp"
#include "glovebridge/hal/outputs/opengloves_port.hpp"

namespace glovebridge::hal::outputs {

opengloves::LineFormat line_format(const OpenGlovesOptions& o) {
  opengloves::LineFormat f;
  f.joints = o.joints && !o.legacy;
  f.trigger_value = !o.legacy;  // P: not known to drivers before 0.6 (docs/OPENGLOVES.md)
  f.buttons = true;
  return f;
}

OpenGlovesSink::OpenGlovesSink(OpenGlovesOptions options, const Clock& clock)
    : opt_(std::move(options)), clock_(clock) {
  in_.reserve(kMaxRequest + kReadChunk);  // read_requests never lets it grow past this
  if (opt_.create_pty) {
    OpenGlovesPty pty = create_opengloves_pty(opt_.baud, opt_.pty_link);
    fd_ = pty.fd;
    reader_path_ = std::move(pty.slave);
  } else {
    reader_path_ = opt_.device;
    open_device();  // a missing device is retried later, like a replugged adapter
  }
}

OpenGlovesSink::~OpenGlovesSink() {
  close_fd();
  if (opt_.create_pty && !opt_.pty_link.empty()) ::unlink(opt_.pty_link.c_str());
}

void OpenGlovesSink::close_fd() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

int OpenGlovesSink::open_device() {
  last_open_try_us_ = clock_.now_us();
  const int fd = open_opengloves_tty(opt_.device, opt_.baud);
  if (fd < 0) return -fd;
  fd_ = fd;
  return 0;
}

void OpenGlovesSink::publish(const Pose& pose) {
  // One port per hand: the driver's port of this hand takes only its poses.
  if (pose.hand != opt_.hand) return;
  if (have_next_) ++stats_.dropped;
  char* end = opengloves::write_line(next_line_.room(), pose, line_format(opt_));
  if (opt_.seq) {  // the soak's sequence check: (SEQ)N before the newline
    --end;
    std::memcpy(end, "(SEQ)", 5);
    end += 5;
    end = write_unsigned(end, pose.seq);
    *end++ = '\n';
  }
  next_line_.set_end(end);
  have_next_ = true;
  poll();
}

void OpenGlovesSink::poll() {
  if (fd_ < 0) {
    if (opt_.create_pty) return;
    if (clock_.now_us() - last_open_try_us_ < opt_.reopen_interval_us) return;
    if (open_device() != 0) return;
  }
  read_requests();
  flush();
}

void OpenGlovesSink::read_requests() {
  char buf[kReadChunk];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n == 0) return;
    if (n < 0) {
      const int err = errno;
      if (err == EAGAIN) return;
      if (opt_.create_pty) {
        // EIO on a PTY master: nobody has the slave open (normal between SteamVR
        // sessions). Whatever waits in the PTY is stale: drop it, so the next
        // reader starts with the newest pose and a whole line.
        if (err == EIO) discard_unread();
        return;
      }
      ++stats_.errors;  // a tty that fails (adapter unplugged): reopen later
      close_fd();
      return;
    }
    in_.append(buf, static_cast<std::size_t>(n));
    std::size_t nl;
    while ((nl = in_.find_first_of("\r\n")) != std::string::npos) {
      const bool info = nl == 1 && in_[0] == 'Z';
      const bool empty = nl == 0;
      in_.erase(0, nl + 1);  // in place: the capacity stays
      if (empty) continue;
      if (info) {
        ++counters_.info_requests;
        reply_.set_end(opengloves::write_info_reply(reply_.room(), opt_.hand));
      } else {
        ++counters_.ignored_lines;
      }
    }
    if (in_.size() > kMaxRequest) in_.clear();  // a runaway line without newline: not the driver
  }
}

void OpenGlovesSink::discard_unread() {
  if (lines_since_discard_ == 0 && in_progress_.empty()) return;
  if (!discard_pty_input(reader_path_)) return;
  counters_.unread_discarded += lines_since_discard_;
  lines_since_discard_ = 0;
  in_progress_.clear();  // its start was in what was just discarded
  in_.clear();
}

void OpenGlovesSink::flush() {
  while (fd_ >= 0) {
    if (in_progress_.empty()) {
      if (!reply_.empty()) {
        in_progress_.take(reply_);
        reply_.clear();
      } else if (have_next_) {
        if (!wire_free()) {
          ++counters_.held_for_wire;
          return;  // the newest pose waits; a newer one replaces it
        }
        in_progress_.take(next_line_);
        have_next_ = false;
        ++stats_.sent;  // counted when started: the remainder always follows
        ++lines_since_discard_;
      } else {
        return;
      }
    }
    const ssize_t n = ::write(fd_, in_progress_.data(), in_progress_.size());
    if (n > 0) on_wire(static_cast<std::size_t>(n));
    if (n == static_cast<ssize_t>(in_progress_.size())) {
      in_progress_.clear();
      continue;
    }
    if (n > 0) {
      ++counters_.partial_writes;
      in_progress_.consume(static_cast<std::size_t>(n));
      return;
    }
    if (n < 0 && errno == EAGAIN) return;
    if (n < 0 && errno == EIO && opt_.create_pty) return;  // no reader: keep the master
    ++stats_.errors;
    in_progress_.clear();
    if (!opt_.create_pty) close_fd();  // unplugged adapter: reopen later
    return;
  }
}

bool OpenGlovesSink::wire_free() const {
  if (opt_.pace && wire_started_ && clock_.now_us() < wire_free_us_) return false;
  if (!opt_.create_pty) {
    // A real tty's driver queue: more than a line waiting means the link is
    // behind whatever the nominal baud says.
    const std::size_t queued = tty_bytes_queued(fd_);
    if (queued > 0 && queued >= opengloves::max_line_length(line_format(opt_))) return false;
  }
  return true;
}

void OpenGlovesSink::on_wire(std::size_t bytes) {
  // 8N1: 10 bits per byte. The wire is busy from when it was last free.
  const std::uint64_t now = clock_.now_us();
  if (!wire_started_ || wire_free_us_ < now) wire_free_us_ = now;
  wire_started_ = true;
  wire_free_us_ += (bytes * 10u * 1'000'000u + static_cast<std::uint64_t>(opt_.baud) - 1) /
                   static_cast<std::uint64_t>(opt_.baud);
}

std::string OpenGlovesSink::describe() const {
  std::string s = "opengloves -> " + reader_path_;
  if (opt_.create_pty)
    s += " (pty" + (opt_.pty_link.empty() ? "" : ", link " + opt_.pty_link) + ")";
  if (fd_ < 0) s += " (not open)";
  // Lines written but flushed unread (no reader on the PTY): --stats shows them.
  if (counters_.unread_discarded > 0)
    s += " (" + std::to_string(counters_.unread_discarded) + " unread lines discarded)";
  return s;
}

}  // namespace glovebridge::hal::outputs
