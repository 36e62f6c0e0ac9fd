#pragma once
// A 5DT serial glove as a GloveSource. For the wired Data Glove 5 it runs the
// command protocol (VRPN vrpn_5dt): 'A' resets (the glove answers 'U'), 'G'
// returns a 32-byte info block starting "BR", then 'D' starts streaming (or 'C'
// asks for one packet at a time). The other models stream without being asked.
// The handshake is a state machine fed from read(), so no call blocks longer
// than its timeout. Unplug (EIO/hangup) or 2 s without a good packet = lost; the
// device is reopened every retry_ms until it answers again.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/glove_source.hpp"
#include "glovebridge/hal/inputs/serial_framer.hpp"

namespace glovebridge::hal::inputs {

inline constexpr std::size_t kDg5InfoSize = 32;

struct Dg5Info {
  int version_major = 0;
  int version_minor = 0;
  bool right_hand = false;
  bool pitch_roll = false;
  std::string name;  // from byte 16, up to the first NUL
};
// Parses the 'G' reply; nullopt unless it starts with "BR".
std::optional<Dg5Info> parse_dg5_info(const std::uint8_t (&block)[kDg5InfoSize]);

struct SerialSourceOptions {
  std::string device;
  int baud = 0;            // 0 = the layout's rate
  bool poll_mode = false;  // command gloves: 'C' per packet instead of 'D'
  int silence_ms = 2000;
  int retry_ms = 500;
  int handshake_timeout_ms = 1000;
  // The board's hand= (nullopt: not said). A glove that says which it is (the
  // info block, a capability byte) is believed, and a disagreement is said.
  std::optional<core::Hand> hand;
};

struct SerialSourceCounters {
  std::uint64_t handshakes = 0;          // completed A/U + G handshakes
  std::uint64_t handshake_failures = 0;  // no 'U' or no good info block in time
  std::uint64_t opens = 0;
};

class SerialGloveSource final : public GloveSource {
 public:
  // Throws std::invalid_argument for an unusable layout or baud rate.
  SerialGloveSource(PacketLayout layout, SerialSourceOptions options, const Clock* clock = nullptr);
  ~SerialGloveSource() override;
  SerialGloveSource(const SerialGloveSource&) = delete;
  SerialGloveSource& operator=(const SerialGloveSource&) = delete;

  ReadResult read(RawFrame& out, int timeout_ms) override;
  SourceStats stats() const override;
  std::string describe() const override;

  const FramerStats& framer_stats() const { return framer_.stats(); }
  const SerialSourceCounters& counters() const { return counters_; }
  const std::optional<Dg5Info>& info() const { return info_; }
  const std::string& last_error() const { return last_error_; }
  std::string why_no_glove() const override { return last_error_; }
  std::string notice() const override;

 private:
  enum class State { closed, wait_reset, wait_info, streaming };
  void close_port();
  // Gives the port up (silent, or gone) with `why`, to be opened again after
  // retry_ms: lost when the glove was delivering, else still a timeout.
  ReadResult give_up_port(std::string why, std::uint64_t now);
  void start_handshake(std::uint64_t now);
  bool input_waiting() const;  // a byte is readable now (poll with no wait)
  void send(char c);
  void consume_handshake(const std::uint8_t* data, std::size_t n, std::uint64_t now);
  // The steps of read(): open the port when its retry time has come (true when
  // it is open); the protocol's deadlines (a handshake step, the poll re-ask,
  // silence), a result when the glove is given up; wait for bytes until
  // `deadline` (at most 50 ms) and take what came.
  bool open_when_due(std::uint64_t now);
  std::optional<ReadResult> check_deadlines(std::uint64_t now);
  enum class Wait { bytes, nothing, gone };
  Wait take_bytes(std::uint64_t deadline, std::uint64_t now);

  SerialFramer framer_;
  SerialSourceOptions opt_;
  MonotonicClock own_clock_;
  const Clock* clock_;
  int fd_ = -1;
  State state_ = State::closed;
  bool delivered_ = false;  // a frame came since the port was opened
  std::uint64_t state_since_us_ = 0;
  std::uint64_t last_packet_us_ = 0;
  std::uint64_t next_retry_us_ = 0;
  std::uint8_t info_buf_[kDg5InfoSize]{};
  std::size_t info_len_ = 0;
  std::optional<Dg5Info> info_;
  std::uint64_t frames_ = 0;
  std::uint64_t losses_ = 0;
  SerialSourceCounters counters_;
  std::string last_error_;
};

}  // namespace glovebridge::hal::inputs
