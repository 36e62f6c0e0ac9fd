// The serial glove source against the PTY emulator: real termios, the real
// command handshake, every model, noise, unplug and replug.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "glovebridge/hal/inputs/serial_glove_source.hpp"
#include "glovebridge/sim/serial_glove_pty.hpp"
#include "temp_dir.hpp"

namespace glovebridge::hal::inputs {

using namespace sim;
using testing::TempDir;

namespace {

// Waits are bounded generously: a busy machine (CI under stress-ng) only makes a
// passing test slower, never failing; a broken source still fails within them.
constexpr int kLongMs = 20000;

std::uint16_t s12(std::uint16_t v) { return static_cast<std::uint16_t>((v * 4095 + 127) / 255); }

SerialSourceOptions opts(const std::string& path) {
  SerialSourceOptions o;
  o.device = path;
  o.retry_ms = 50;
  // A handshake step that got no answer is retried after 3 s (several retries
  // fit in one kLongMs wait, so a step lost while the emulator was starting is
  // not a failure); a test meaning to time out sets its own deadline or jumps a
  // JumpClock.
  o.handshake_timeout_ms = 3000;
  o.silence_ms = 30000;
  return o;
}

// Reads until a frame comes or `ms` pass; the glove thread runs meanwhile.
ReadResult read_until_frame(GloveSource& s, RawFrame& f, int ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  ReadResult r = ReadResult::timeout;
  while (std::chrono::steady_clock::now() < end) {
    r = s.read(f, 20);
    if (r == ReadResult::frame || r == ReadResult::lost) return r;
  }
  return r;
}

// Reads until `want` comes or `ms` pass (frames and timeouts before it are fine).
bool read_until(GloveSource& s, RawFrame& f, ReadResult want, int ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < end)
    if (s.read(f, 20) == want) return true;
  return false;
}

// Reads until a frame whose first count is `c0` comes (bounded).
bool read_until_counts(GloveSource& s, RawFrame& f, std::uint16_t c0, int ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < end)
    if (s.read(f, 20) == ReadResult::frame && f.counts[0] == c0) return true;
  return false;
}

// Real monotonic time plus an offset the test moves: the source's deadlines
// (silence, handshake steps) fire when the test jumps, never because the
// machine was busy, while read()'s own waits still end in real time.
class JumpClock final : public Clock {
 public:
  std::uint64_t now_us() const override { return real_.now_us() + offset_us_; }
  void jump_ms(std::uint64_t ms) { offset_us_ += ms * 1000u; }

 private:
  MonotonicClock real_;
  std::uint64_t offset_us_ = 0;
};

}  // namespace

TEST(SerialPty, Dg5HandshakeThenStream) {
  TempDir dir;
  SerialGloveOptions go;
  go.link = dir / "ttyGLOVE";
  go.name = "unit-glove";
  go.right_hand = false;
  SerialGlovePty glove(go);
  glove.set_values({10, 50, 100, 200, 250});
  glove.start();

  SerialGloveSource src(*find_layout("dg5"), opts(glove.path()));
  RawFrame f;
  ASSERT_EQ(read_until_frame(src, f, kLongMs), ReadResult::frame) << src.last_error();
  EXPECT_EQ(f.counts,
            (std::array<std::uint16_t, 5>{s12(10), s12(50), s12(100), s12(200), s12(250)}));
  // reset, info, stream (after any retried reset on a busy machine)
  const std::string seen = glove.commands_seen();
  ASSERT_NE(seen.rfind('A'), std::string::npos) << seen;
  EXPECT_EQ(seen.substr(seen.rfind('A')), "AGD") << seen;
  ASSERT_TRUE(src.info());
  EXPECT_EQ(src.info()->name, "unit-glove");
  EXPECT_FALSE(src.info()->right_hand);
  // The board did not say hand=left: told once (the bridge prints notice()).
  EXPECT_NE(src.notice().find("the glove says it is a left glove but this source is the right "
                              "hand's"),
            std::string::npos)
      << src.notice();
  EXPECT_TRUE(src.info()->pitch_roll);
  EXPECT_EQ(src.info()->version_major, 1);
  EXPECT_EQ(src.info()->version_minor, 2);
  EXPECT_EQ(src.counters().handshakes, 1u);
  for (int i = 0; i < 20; ++i) ASSERT_EQ(read_until_frame(src, f, kLongMs), ReadResult::frame);
  EXPECT_EQ(src.stats().malformed, 0u);
  EXPECT_EQ(src.framer_stats().skipped_bytes, 0u);
}

TEST(SerialPty, Dg5PollModeAsksForEachPacket) {
  TempDir dir;
  SerialGloveOptions go;
  go.link = dir / "tty";
  SerialGlovePty glove(go);
  glove.set_values({1, 2, 3, 4, 5});
  glove.start();
  auto o = opts(glove.path());
  o.poll_mode = true;
  SerialGloveSource src(*find_layout("dg5"), o);
  RawFrame f;
  for (int i = 0; i < 5; ++i) ASSERT_EQ(read_until_frame(src, f, kLongMs), ReadResult::frame);
  EXPECT_FALSE(glove.streaming());
  const std::string cmds = glove.commands_seen();
  EXPECT_EQ(cmds.substr(0, 3), "AGC");
  EXPECT_GE(std::count(cmds.begin(), cmds.end(), 'C'), 5);
  EXPECT_EQ(cmds.find('D'), std::string::npos);
}

TEST(SerialPty, Dg5WithPadByte) {
  TempDir dir;
  SerialGloveOptions go;
  go.model = SerialModel::dg5_pad;
  go.link = dir / "tty";
  SerialGlovePty glove(go);
  glove.set_values({0x55, 0x80, 0x55, 0x80, 0x55});  // pad and header values in the data too
  glove.start();
  SerialGloveSource src(*find_layout("dg5"), opts(glove.path()));
  RawFrame f;
  for (int i = 0; i < 30; ++i) ASSERT_EQ(read_until_frame(src, f, kLongMs), ReadResult::frame);
  EXPECT_EQ(f.counts[0], s12(0x55));
  EXPECT_EQ(f.counts[1], s12(0x80));
  EXPECT_GE(src.framer_stats().pads, 29u);
  EXPECT_EQ(src.framer_stats().skipped_bytes, 0u);
}

TEST(SerialPty, WirelessStreamsWithoutCommands) {
  TempDir dir;
  SerialGloveOptions go;
  go.model = SerialModel::dg5_wireless;
  go.link = dir / "tty";
  SerialGlovePty glove(go);
  glove.set_values({200, 150, 100, 50, 0});
  glove.start();
  SerialGloveSource src(*find_layout("dg5-wireless"), opts(glove.path()));
  RawFrame f;
  for (int i = 0; i < 10; ++i) ASSERT_EQ(read_until_frame(src, f, kLongMs), ReadResult::frame);
  EXPECT_EQ(f.counts[0], s12(200));
  EXPECT_EQ(f.counts[4], 0);
  EXPECT_EQ(glove.commands_seen(), "");  // the source must not talk to a send-only glove
  EXPECT_EQ(src.counters().handshakes, 0u);
}

TEST(SerialPty, Dg16WithInterleavedInfoPackets) {
  TempDir dir;
  SerialGloveOptions go;
  go.model = SerialModel::dg16;
  go.link = dir / "tty";
  go.info_every = 5;
  go.rate_hz = 200;
  SerialGlovePty glove(go);
  glove.set_values({100, 1000, 2000, 3000, 4095});
  glove.start();
  SerialGloveSource src(*find_layout("dg16"), opts(glove.path()));
  RawFrame f;
  for (int i = 0; i < 30; ++i) ASSERT_EQ(read_until_frame(src, f, kLongMs), ReadResult::frame);
  EXPECT_EQ(f.counts, (std::array<std::uint16_t, 5>{100, 1000, 2000, 3000, 4095}));
  EXPECT_GE(src.framer_stats().others, 4u);
  EXPECT_EQ(src.framer_stats().skipped_bytes, 0u);
}

TEST(SerialPty, NoisyLineIsCountedAndNeverStops) {
  TempDir dir;
  SerialGloveOptions go;
  go.link = dir / "tty";
  go.rate_hz = 300;
  SerialGlovePty glove(go);
  glove.set_values({1, 2, 3, 4, 5});
  glove.start();
  SerialGloveSource src(*find_layout("dg5"), opts(glove.path()));
  RawFrame f;
  ASSERT_EQ(read_until_frame(src, f, kLongMs), ReadResult::frame);
  // Between the glove's packets: random bursts, and packets with a bad checksum.
  std::mt19937 rng(3);
  int frames = 0;
  for (int i = 0; i < 60; ++i) {
    std::vector<std::uint8_t> junk(1 + rng() % 10);
    for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
    glove.write_raw(junk);
    glove.write_raw(glove.packet({9, 9, 9, 9, 9}, /*corrupt=*/true));
    // Then good packets with a value new to this round: waiting for that value
    // (not just any frame, which may have been on the line already) makes
    // every burst sit between good packets, however the threads were scheduled.
    const auto v = static_cast<std::uint16_t>(20 + i);
    glove.set_values({v, v, v, v, v});
    if (read_until_counts(src, f, s12(v), kLongMs)) ++frames;
  }
  EXPECT_EQ(frames, 60);
  const auto& fs = src.framer_stats();
  EXPECT_GE(fs.checksum_failures, 60u);  // at least every corrupt packet
  EXPECT_GE(fs.resyncs, 60u);            // each burst threw the framer out of sync once at least
  EXPECT_EQ(src.stats().malformed, fs.checksum_failures + fs.check_failures);
  EXPECT_EQ(src.stats().losses, 0u);
  // The corrupt packets carried 9s; no good frame may show them.
  EXPECT_NE(f.counts[0], s12(9));
}

TEST(SerialPty, UnplugIsLostReplugRedoesTheHandshake) {
  TempDir dir;
  SerialGloveOptions go;
  go.link = dir / "tty";
  SerialGlovePty glove(go);
  glove.set_values({40, 40, 40, 40, 40});
  glove.start();
  SerialGloveSource src(*find_layout("dg5"), opts(glove.path()));
  RawFrame f;
  ASSERT_EQ(read_until_frame(src, f, kLongMs), ReadResult::frame);

  glove.unplug();
  // Frames still on the line may come first; then the loss.
  EXPECT_TRUE(read_until(src, f, ReadResult::lost, kLongMs));
  EXPECT_EQ(src.stats().losses, 1u);
  // The link goes with the glove, as udev's by-id links do. It used to dangle,
  // naming the freed PTY number, which the kernel gave to the next PTY opened
  // (another test's glove, run in parallel): the source talked to that glove
  // and reset it (both tests failed under load). A stranger glove opened now
  // takes the freed number if the kernel reuses it; it must never be read.
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(go.link)));
  SerialGloveOptions so;
  so.model = SerialModel::dg5_wireless;  // streams without being asked
  SerialGlovePty stranger(so);
  stranger.set_values({7, 7, 7, 7, 7});
  stranger.start();
  // While it is away: timeouts, not more losses.
  for (int i = 0; i < 10; ++i) EXPECT_EQ(src.read(f, 50), ReadResult::timeout);
  EXPECT_EQ(src.stats().losses, 1u);
  stranger.stop();

  glove.set_values({41, 41, 41, 41, 41});
  glove.replug();
  ASSERT_EQ(read_until_frame(src, f, kLongMs), ReadResult::frame) << src.last_error();
  EXPECT_EQ(f.counts[0], s12(41));
  EXPECT_EQ(src.counters().handshakes, 2u);
  EXPECT_EQ(src.stats().losses, 1u);
}

TEST(SerialPty, SilentGloveIsLostAfterTheSilenceTime) {
  TempDir dir;
  SerialGloveOptions go;
  go.link = dir / "tty";
  SerialGlovePty glove(go);
  glove.start();
  auto o = opts(glove.path());
  // A silence time far beyond any stall of a busy machine: only the test's
  // clock jump below makes the glove silent for that long. A handshake step
  // that times out is retried (counted as a failure, not a handshake).
  o.silence_ms = 60000;
  o.handshake_timeout_ms = 2000;
  JumpClock clock;
  SerialGloveSource src(*find_layout("dg5"), o, &clock);
  RawFrame f;
  ASSERT_TRUE(read_until(src, f, ReadResult::frame, kLongMs))
      << src.last_error() << "; glove saw \"" << glove.commands_seen() << "\", opens "
      << src.counters().opens << ", handshake failures " << src.counters().handshake_failures;
  glove.stop();  // the line stays up but nothing more is sent
  // Frames already on the line are still read; then one silence time passes.
  while (src.read(f, 50) == ReadResult::frame) {
  }
  clock.jump_ms(60000);
  EXPECT_TRUE(read_until(src, f, ReadResult::lost, kLongMs)) << src.last_error();
  EXPECT_NE(src.last_error().find("no good packet for 60000 ms"), std::string::npos)
      << src.last_error();
  EXPECT_EQ(src.stats().losses, 1u);
  glove.start();  // it answers again: a fresh handshake and frames
  ASSERT_TRUE(read_until(src, f, ReadResult::frame, kLongMs)) << src.last_error();
  EXPECT_EQ(src.counters().handshakes, 2u);
  EXPECT_EQ(src.stats().losses, 1u);
}

TEST(SerialPty, LateReaderIsNotALostGlove) {
  // The caller comes back after the silence time, but the glove kept sending:
  // the bytes waiting on the line are read before silence is declared.
  TempDir dir;
  SerialGloveOptions go;
  go.link = dir / "tty";
  SerialGlovePty glove(go);
  glove.start();
  auto o = opts(glove.path());
  o.silence_ms = 60000;
  o.handshake_timeout_ms = 60000;
  JumpClock clock;
  SerialGloveSource src(*find_layout("dg5"), o, &clock);
  RawFrame f;
  ASSERT_TRUE(read_until(src, f, ReadResult::frame, kLongMs)) << src.last_error();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // packets pile up
  clock.jump_ms(60000);  // as if the caller had been away a whole silence time
  EXPECT_EQ(src.read(f, 1000), ReadResult::frame) << src.last_error();
  EXPECT_EQ(src.stats().losses, 0u);
}

TEST(SerialPty, DeadGloveFailsTheHandshakeWithoutBlocking) {
  TempDir dir;
  SerialGloveOptions go;
  go.model = SerialModel::dg5_wireless;  // ignores 'A': a wired-protocol handshake never completes
  go.link = dir / "tty";
  SerialGlovePty glove(go);  // not started: never sends anything
  auto o = opts(glove.path());
  o.handshake_timeout_ms = 100;
  SerialGloveSource src(*find_layout("dg5"), o);
  RawFrame f;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 20; ++i) EXPECT_EQ(src.read(f, 20), ReadResult::timeout);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0)
          .count();
  // 20 reads of 20 ms each: a read() that waited for the glove (which never
  // answers) would never return; the bound is loose so a busy machine passes.
  EXPECT_LT(ms, kLongMs);
  EXPECT_GE(src.counters().handshake_failures, 1u);
  EXPECT_EQ(src.stats().losses, 0u);
  EXPECT_NE(src.last_error().find("no 'U'"), std::string::npos);
}

TEST(SerialPty, MissingDeviceIsATimeoutWithTheReason) {
  SerialGloveSource src(*find_layout("dg5"), opts("/nonexistent/ttyUSB9"));
  RawFrame f;
  EXPECT_EQ(src.read(f, 10), ReadResult::timeout);
  EXPECT_NE(src.last_error().find("/nonexistent/ttyUSB9"), std::string::npos);
}

}  // namespace glovebridge::hal::inputs
