#pragma once
// OpenGloves output on a serial line: one alpha-encoded line per pose at
// 115200 baud 8N1, and the info reply when the driver asks with "Z".
//
// Two ways to get a line:
// - `device`: open an existing tty (a USB serial gadget /dev/ttyGS0, a UART, or
//   the slave side of a PTY someone else made); reopened if it goes away;
// - `pty`: create a PTY here and publish its slave path (optionally through a
//   symlink), so a reader on the same machine (the simulator, a test, or socat
//   bridging to a PC) opens that. The master stays open for the sink's life.
//
// Never stalls: a line that cannot be written completely keeps its remainder,
// which always goes before anything else (a receiver never sees a torn line);
// meanwhile only the newest pose's line waits, and each one it replaces counts
// as dropped. Never lets latency grow: with `pace` the sink models the wire
// (10 bits per byte at `baud`, by the injected clock) and starts a line only
// once the previous one has left it, so no queue builds up in the kernel's
// buffers when the link is slower than the pose rate; a tty's own output queue
// (TIOCOUTQ) holding more than a line also holds the next one back.
#include <algorithm>
#include <cstdint>
#include <string>

#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/outputs/fixed_line.hpp"
#include "glovebridge/hal/outputs/opengloves_codec.hpp"
#include "glovebridge/hal/pose_sink.hpp"

namespace glovebridge::hal::outputs {

struct OpenGlovesOptions {
  std::string device;  // tty to open; empty with `create_pty`
  bool create_pty = false;
  std::string pty_link;  // with create_pty: symlink to the slave path
  opengloves::Hand hand = opengloves::Hand::right;
  bool joints = true;  // send the (XAA)..(XAD) joint keys
  // Append (SEQ)N, the pose's sequence number, to each line: not an OpenGloves
  // key (the driver looks up the keys it knows), for the soak and tests to
  // check that no line is lost or repeated without being counted.
  bool seq = false;
  // Drivers before 0.6 (0.4.x misreads the joint keys' letters, 0.5.x logs a
  // warning per packet for them): whole-finger curls and the button keys only.
  bool legacy = false;
  int baud = 115200;  // the line speed, and the pacing rate
  bool pace = true;   // model the wire at `baud` (no for a link faster than its nominal baud)
  std::uint64_t reopen_interval_us = 1'000'000;
};

struct OpenGlovesCounters {
  std::uint64_t info_requests = 0;  // "Z" lines answered
  std::uint64_t ignored_lines = 0;  // other lines from the driver (force feedback, haptics)
  std::uint64_t partial_writes = 0;
  std::uint64_t unread_discarded = 0;  // pty: lines no reader took, dropped when none was there
  std::uint64_t held_for_wire = 0;     // times the newest line waited for the wire to free
};

// The line's format for these options.
opengloves::LineFormat line_format(const OpenGlovesOptions& o);

class OpenGlovesSink final : public PoseSink {
 public:
  OpenGlovesSink(OpenGlovesOptions options, const Clock& clock);  // throws std::runtime_error
  ~OpenGlovesSink() override;

  void publish(const Pose& pose) override;
  void poll() override;
  SinkStats stats() const override { return stats_; }
  std::string describe() const override;

  // The path a reader opens: the PTY slave, or the device itself.
  const std::string& reader_path() const { return reader_path_; }
  const OpenGlovesCounters& counters() const { return counters_; }

 private:
  int open_device();
  void read_requests();
  void flush();
  void close_fd();
  void discard_unread();
  bool wire_free() const;
  void on_wire(std::size_t bytes);

  OpenGlovesOptions opt_;
  const Clock& clock_;
  // Room for any line this sink sends: the longest pose line, "(SEQ)" and a
  // sequence number's ten digits, or the info reply; and the digit writer's
  // room past the end (hal::write_unsigned's contract).
  static constexpr std::size_t kSeqRoom = 5 + 10;
  static_assert(sizeof(Pose::seq) <= 4, "(SEQ)N: ten digits at most");
  static constexpr std::size_t kLineRoom =
      std::max(opengloves::kLongestLine + kSeqRoom, opengloves::kInfoReplyRoom) + hal::kNumberRoom;
  using Line = FixedLine<kLineRoom>;
  // The longest line the driver sends that the sink keeps (anything longer is
  // not the driver and is dropped).
  static constexpr std::size_t kMaxRequest = 1024;
  static constexpr std::size_t kReadChunk = 256;

  int fd_ = -1;
  std::string reader_path_;
  std::string in_;    // bytes from the driver not yet ending in a newline (reserved once)
  Line in_progress_;  // unsent tail of a line already started
  Line next_line_;    // the newest pose's line, not started
  bool have_next_ = false;
  std::uint64_t lines_since_discard_ = 0;
  Line reply_;  // an info reply waiting to go (sent between lines)
  std::uint64_t last_open_try_us_ = 0;
  std::uint64_t wire_free_us_ = 0;  // when the bytes written so far have left the wire
  bool wire_started_ = false;
  SinkStats stats_;
  OpenGlovesCounters counters_;
};

}  // namespace glovebridge::hal::outputs
