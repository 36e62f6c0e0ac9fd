// The OpenGloves alpha encoding, and the sink on real PTYs (both the one the
// sink creates and one opened by path), including the "Z" info request.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdint>
#include <iostream>
#include <vector>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/outputs/finger_curl.hpp"
#include "glovebridge/hal/outputs/opengloves_sink.hpp"
#include "glovebridge/hal/outputs/output_factory.hpp"
#include "glovebridge/hal/pose_gestures.hpp"
#include "test_poses.hpp"

namespace glovebridge::hal::outputs {
namespace {

TEST(OpenGlovesCodec, StraightAndFullyCurledHands) {
  Pose open;
  derive_gestures(open);
  // Never all zero: the driver drops a packet equal to its empty one.
  EXPECT_EQ(opengloves::encode_line(open, false), "A1B0C0D0E0P0\n");
  EXPECT_EQ(opengloves::encode_line(open, true).rfind("A1(AAA)1(AAB)0", 0), 0u);
  Pose fist;
  for (int j = 0; j < kJoints; ++j)
    fist.angle_deg[j] = static_cast<float>(core::kDefaultFullCurlDeg[j]) + 10.0f;
  derive_gestures(fist);
  // Grab, pinch and trigger: L, M, I (the driver's keys), P the analog trigger.
  EXPECT_EQ(opengloves::encode_line(fist, false), "A4095B4095C4095D4095E4095P4095ILM\n");
  const std::string line = opengloves::encode_line(fist, true);
  EXPECT_EQ(line.rfind("A4095(AAA)4095(AAB)4095(AAC)4095(AAD)4095B4095(BAA)4095", 0), 0u) << line;
}

TEST(OpenGlovesCodec, GestureKeysAndTheLegacyFormat) {
  Pose p;
  p.angle_deg[3] = 90.0f;  // index fully curled: trigger; pinch is (0 + 1) / 2, not above half
  p.angle_deg[4] = 100.0f;
  p.angle_deg[5] = 70.0f;
  derive_gestures(p);
  EXPECT_EQ(p.buttons, kButtonTrigger);
  std::string err;
  const auto kv = opengloves::parse_line(opengloves::encode_line(p, true), err);
  ASSERT_TRUE(kv.has_value()) << err;
  EXPECT_EQ(kv->at("P"), 4095) << "the analog trigger is the index curl";
  EXPECT_EQ(kv->count("I"), 1u);
  EXPECT_EQ(kv->count("L"), 0u);
  opengloves::LineFormat legacy;
  legacy.joints = false;
  legacy.trigger_value = false;
  OpenGlovesOptions o;
  o.legacy = true;
  const auto f = line_format(o);
  EXPECT_FALSE(f.joints);
  EXPECT_FALSE(f.trigger_value);
  const std::string l = opengloves::encode_line(p, f);
  EXPECT_EQ(l.find('('), std::string::npos) << "no joint key for drivers before 0.6: " << l;
  EXPECT_EQ(l.find('P'), std::string::npos) << l;
  EXPECT_EQ(l, opengloves::encode_line(p, legacy));
  EXPECT_LE(opengloves::encode_line(p, true).size(), opengloves::max_line_length({}));
}

TEST(OpenGlovesCodec, JointsFollowTheDocumentedBoneMapping) {
  Pose p;
  p.angle_deg[0] = 60.0f;   // thumb cmc: 60/120 = 0.5
  p.angle_deg[1] = 12.5f;   // thumb mcp: 12.5/50 = 0.25
  p.angle_deg[2] = 52.5f;   // thumb ip: 52.5/70 = 0.75
  p.angle_deg[3] = 45.0f;   // index mcp: 45/90 = 0.5
  p.angle_deg[4] = 100.0f;  // index pip: 1
  p.angle_deg[5] = -5.0f;   // index dip: hyperextended -> 0
  derive_gestures(p);       // curls from 0 degrees to the default full curl
  std::string err;
  const auto kv = opengloves::parse_line(opengloves::encode_line(p, true), err);
  ASSERT_TRUE(kv.has_value()) << err;
  auto at = [&](const char* k) { return kv->at(k); };
  EXPECT_EQ(at("(AAA)"), 2048);  // round(0.5 * 4095)
  EXPECT_EQ(at("(AAB)"), 1024);
  EXPECT_EQ(at("(AAC)"), 3071);
  EXPECT_EQ(at("(AAD)"), 3071);  // tip follows ip
  EXPECT_EQ(at("(BAA)"), 2048);  // metacarpal follows mcp
  EXPECT_EQ(at("(BAB)"), 2048);
  EXPECT_EQ(at("(BAC)"), 4095);
  EXPECT_EQ(at("(BAD)"), 0);
  EXPECT_EQ(at("A"), 2048);  // mean of 0.5, 0.25, 0.75
  EXPECT_EQ(at("B"), 2048);  // mean of 0.5, 1, 0
  EXPECT_EQ(kv->size(), 25u + 1u) << "25 curl keys and P (no button is on)";
}

TEST(OpenGlovesCodec, InfoReplyAndParseErrors) {
  EXPECT_EQ(opengloves::info_reply(opengloves::Hand::left), "(ZV)1(ZG)0(ZH)0\n");
  EXPECT_EQ(opengloves::info_reply(opengloves::Hand::right, 7), "(ZV)7(ZG)0(ZH)1\n");
  std::string err;
  EXPECT_FALSE(opengloves::parse_line("A12(AB", err).has_value());
  EXPECT_EQ(err, "column 4: unterminated or empty (KEY)");
  EXPECT_FALSE(opengloves::parse_line("A12 B3", err).has_value());
  EXPECT_EQ(err, "column 4: unexpected character ' '");
}

// Reads one line from `fd` (blocking up to 20 s in total: generous, so a busy
// machine where the pty hands bytes over late only makes the test slower).
std::string read_line(int fd) {
  std::string s;
  char c;
  for (int waited = 0; waited < 20000;) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) {
      waited += 50;
      continue;
    }
    if (::read(fd, &c, 1) != 1) break;
    s += c;
    if (c == '\n') return s;
  }
  return s;
}

// The clock the factory's sinks keep (the bridge passes its own).
const Clock& factory_clock() {
  static const MonotonicClock clock;
  return clock;
}

BoardEntry sink_line(const std::string& line) {
  return parse_board("board t\nsource x\nsink " + line + "\n", "test.board").entries.back();
}

TEST(OpenGlovesSink, StreamsLinesAndAnswersInfoOverItsOwnPty) {
  // The left port of a two-glove board: it takes the left hand's poses only.
  const std::string link = ::testing::TempDir() + "/og-" + std::to_string(::getpid());
  auto sink = make_output_sink(sink_line("opengloves pty=yes pace=no hand=left link=" + link),
                               factory_clock(), core::kBothHands);
  ASSERT_NE(sink, nullptr);
  const int fd = ::open(link.c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(fd, 0) << "cannot open the pty through " << link;
  termios t{};
  ASSERT_EQ(::tcgetattr(fd, &t), 0);
  EXPECT_EQ(::cfgetospeed(&t), static_cast<speed_t>(B115200));
  EXPECT_EQ(t.c_lflag & ICANON, 0u) << "the line must be raw";

  for (std::uint32_t n = 0; n < 20; ++n) {
    Pose right = testing::make_pose(1000 + n);
    sink->publish(right);  // the other hand's: not for this port
    Pose p = testing::make_pose(n);
    p.hand = core::Hand::left;
    sink->publish(p);
    const std::string line = read_line(fd);
    EXPECT_EQ(line, opengloves::encode_line(p, true));
    std::string err;
    const auto kv = opengloves::parse_line(line, err);
    ASSERT_TRUE(kv.has_value()) << err;
    for (int f = 0; f < kFingers; ++f) {
      EXPECT_EQ(kv->at(std::string(1, static_cast<char>('A' + f))), curl_to_int(finger_curl(p, f)));
    }
  }
  ASSERT_EQ(::write(fd, "Z\n", 2), 2);  // what the driver sends to ask for info
  for (int i = 0; i < 2000; ++i) {      // up to 20 s: the pty may hand "Z\n" over late
    sink->poll();
    pollfd pf{fd, POLLIN, 0};
    if (::poll(&pf, 1, 10) > 0) break;
  }
  EXPECT_EQ(read_line(fd), "(ZV)1(ZG)0(ZH)0\n");
  ::close(fd);
  sink.reset();
  EXPECT_NE(::access(link.c_str(), F_OK), 0) << "the link should go with the sink";
}

// Every key present and every value at four digits: what the sink's storage
// is sized for (opengloves_sink.hpp, kLineRoom).
Pose widest_pose(core::Hand hand) {
  Pose p;
  p.joint_curl.fill(1.0f);
  p.buttons = kButtonGrab | kButtonPinch | kButtonTrigger;
  p.seq = UINT32_MAX;
  p.hand = hand;
  return p;
}

TEST(OpenGlovesCodec, TheWidestPoseMakesTheLongestLineOfEveryFormat) {
  const Pose p = widest_pose(core::Hand::right);
  for (int bits = 0; bits < 8; ++bits) {
    opengloves::LineFormat f;
    f.joints = bits & 1;
    f.trigger_value = bits & 2;
    f.buttons = bits & 4;
    EXPECT_EQ(opengloves::encode_line(p, f).size(), opengloves::max_line_length(f)) << bits;
  }
  EXPECT_EQ(opengloves::kLongestLine, 214u);
  // The widest info reply: a firmware version of ten digits and a sign.
  EXPECT_EQ(opengloves::info_reply(opengloves::Hand::right, INT_MIN),
            "(ZV)-2147483648(ZG)0(ZH)1\n");
  EXPECT_EQ(opengloves::info_reply(opengloves::Hand::right, INT_MIN).size(),
            opengloves::kInfoReplyRoom);
}

TEST(OpenGlovesSink, TheLongestLineGoesOutWholeWithItsSequenceNumber) {
  auto sink = make_output_sink(sink_line("opengloves pty=yes pace=no seq=yes hand=left"),
                               factory_clock(), core::kBothHands);
  ASSERT_NE(sink, nullptr);
  const auto& og = dynamic_cast<const OpenGlovesSink&>(*sink);
  const int fd = ::open(og.reader_path().c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(fd, 0) << og.reader_path();
  const Pose p = widest_pose(core::Hand::left);
  std::string expected = opengloves::encode_line(p, true);
  expected.insert(expected.size() - 1, "(SEQ)4294967295");
  for (int i = 0; i < 3; ++i) {
    sink->publish(p);
    EXPECT_EQ(read_line(fd), expected);
  }
  ::close(fd);
}

TEST(OpenGlovesSink, AReaderThatComesLateStartsWithTheNewestPose) {
  ManualClock clock;
  OpenGlovesOptions o;
  o.create_pty = true;
  o.pace = false;  // the kernel's buffers, not the wire model, are what this tests
  OpenGlovesSink sink(o, clock);
  for (std::uint32_t n = 0; n < 500; ++n) sink.publish(testing::make_pose(n));  // nobody reads
  EXPECT_GT(sink.counters().unread_discarded, 0u);
  const int fd = ::open(sink.reader_path().c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(fd, 0);
  // What a reader finds on opening: at most the newest line, whole, then the
  // next pose. Read in order rather than by a short poll, so a pty that hands
  // the bytes over late cannot make the two lines look swapped.
  sink.publish(testing::make_pose(500));
  const std::string newest = opengloves::encode_line(testing::make_pose(499), true);
  const std::string next = opengloves::encode_line(testing::make_pose(500), true);
  std::string line = read_line(fd);
  if (line == newest) line = read_line(fd);
  EXPECT_EQ(line, next);
  ::close(fd);
}

TEST(OpenGlovesSink, SlowReaderNeverStallsNorTearsALine) {
  int master = -1, slave = -1;
  char name[128];
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  ManualClock clock;
  OpenGlovesOptions o;
  o.device = name;
  o.pace = false;  // the kernel's buffers, not the wire model, are what this tests
  OpenGlovesSink sink(o, clock);
  const std::uint32_t total = 3000;  // ~400 KB: far more than the pty buffers
  for (std::uint32_t n = 0; n < total; ++n) sink.publish(testing::make_pose(n));
  EXPECT_GT(sink.stats().dropped, 0u) << "the pty never filled: the test proves nothing";
  // Now read everything (the master side reads what the sink wrote to the slave).
  // Until the newest pose (the last line the sink can send) has come, bounded
  // at 20 s: an idle count would end early when the machine is busy.
  const std::string last = opengloves::encode_line(testing::make_pose(total - 1), true);
  std::string all;
  char buf[4096];
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < give_up) {
    sink.poll();
    if (all.size() >= last.size() && all.compare(all.size() - last.size(), last.size(), last) == 0)
      break;
    pollfd pf{master, POLLIN, 0};
    if (::poll(&pf, 1, 20) <= 0) continue;
    const ssize_t n = ::read(master, buf, sizeof buf);
    if (n <= 0) break;
    all.append(buf, static_cast<std::size_t>(n));
  }
  std::size_t lines = 0, start = 0, nl;
  while ((nl = all.find('\n', start)) != std::string::npos) {
    std::string err;
    EXPECT_TRUE(opengloves::parse_line(all.substr(start, nl - start), err).has_value()) << err;
    EXPECT_EQ(all[start], 'A') << "torn line at byte " << start;
    start = nl + 1;
    ++lines;
  }
  EXPECT_EQ(start, all.size()) << "a partial line was left";
  EXPECT_EQ(lines, sink.stats().sent);
  EXPECT_EQ(sink.stats().sent + sink.stats().dropped, total);
  EXPECT_EQ(all.substr(all.rfind('\n', all.size() - 2) + 1),
            opengloves::encode_line(testing::make_pose(total - 1), true))
      << "the last line must be the newest pose";
  ::close(master);
  ::close(slave);
}

// Lines through a real PTY, paced as a 115200 baud UART carries them: the
// sink publishes 75 poses a second by an injected clock; the test records when
// (clock time) each line was written, reads every byte back through the PTY,
// checks each line is the pose it claims, and then plays the bytes through a
// model UART (10 bits per byte at 115200, a byte leaves once written and once
// the byte before it has left). A line's age at arrival is how many newer
// poses had been published when its last byte arrived. Nothing depends on the
// machine's speed: the kernel may hand the bytes over as late as it likes.
struct PacedRun {
  int worst_age = 0;
  std::uint64_t lines = 0, dropped = 0;
};

PacedRun run_paced(bool pace, bool joints) {
  PacedRun r;
  int master = -1, slave = -1;
  char name[128];
  if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) return r;
  ManualClock clock;
  OpenGlovesOptions o;
  o.device = name;
  o.pace = pace;
  o.joints = joints;
  OpenGlovesSink sink(o, clock);
  constexpr std::uint64_t kFrameUs = 1'000'000 / 75;
  constexpr int kPoses = 600;  // 8 s of glove; ~120 KB unpaced, more than the pty buffers
  struct Sent {
    std::uint32_t seq;
    std::uint64_t t_us;
    std::string line;
  };
  std::vector<Sent> sent;
  std::vector<std::uint64_t> published_at;
  std::string all;
  char buf[4096];
  const auto drain = [&] {
    for (;;) {
      const ssize_t n = ::read(master, buf, sizeof buf);
      if (n <= 0) return;
      all.append(buf, static_cast<std::size_t>(n));
    }
  };
  ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  for (std::uint32_t n = 0; n < kPoses; ++n) {
    clock.advance_us(kFrameUs);
    const Pose p = testing::make_pose(n);
    published_at.push_back(clock.now_us());
    const auto before = sink.stats().sent;
    sink.publish(p);
    if (sink.stats().sent != before)
      sent.push_back({n, clock.now_us(), opengloves::encode_line(p, line_format(o))});
    drain();  // keeps the pty from filling in the unpaced run (its lines must all arrive)
  }
  std::size_t want = 0;
  for (const auto& s : sent) want += s.line.size();
  for (int i = 0; i < 2000 && all.size() < want; ++i) {  // up to 20 s for a late pty
    pollfd pf{master, POLLIN, 0};
    ::poll(&pf, 1, 10);
    drain();
  }
  EXPECT_EQ(all.size(), want) << "bytes lost in the pty";
  std::size_t at = 0;
  double uart_free_us = 0;
  constexpr double kByteUs = 10.0 * 1e6 / 115200;
  for (const auto& s : sent) {
    EXPECT_EQ(all.compare(at, s.line.size(), s.line), 0) << "line of pose " << s.seq;
    at += s.line.size();
    uart_free_us = std::max(uart_free_us, static_cast<double>(s.t_us)) +
                   kByteUs * static_cast<double>(s.line.size());
    int newer = 0;
    for (std::uint32_t k = s.seq + 1; k < published_at.size(); ++k)
      if (static_cast<double>(published_at[k]) <= uart_free_us) ++newer;
    r.worst_age = std::max(r.worst_age, newer);
  }
  r.lines = sent.size();
  r.dropped = sink.stats().dropped;
  ::close(master);
  ::close(slave);
  return r;
}

TEST(OpenGlovesSink, PacedAt115200LinesArriveAtMostTwoFramesOld) {
  const PacedRun full = run_paced(true, true);
  std::cout << "paced, joint keys: " << full.lines << " lines of 600 poses, worst age "
            << full.worst_age << " frames, dropped " << full.dropped << "\n";
  EXPECT_LE(full.worst_age, 2);
  EXPECT_GE(full.lines, 280u) << "at least every other pose gets through";
  // Every pose was sent or replaced, except perhaps the newest, still waiting.
  EXPECT_GE(full.lines + full.dropped, 599u);
  EXPECT_LE(full.lines + full.dropped, 600u);
  const PacedRun short_lines = run_paced(true, false);
  std::cout << "paced, whole-finger keys: " << short_lines.lines << " lines, worst age "
            << short_lines.worst_age << "\n";
  EXPECT_LE(short_lines.worst_age, 1);
  EXPECT_EQ(short_lines.lines, 600u) << "a short line fits every frame at 115200";
  // Without the wire model every line is written and the UART falls behind:
  // the measurement itself can see latency grow.
  const PacedRun unpaced = run_paced(false, true);
  std::cout << "unpaced: worst age " << unpaced.worst_age << " frames\n";
  EXPECT_GT(unpaced.worst_age, 10);
}

TEST(OutputFactory, UnknownTypesAndBadOptions) {
  EXPECT_EQ(make_output_sink(sink_line("teletype"), factory_clock()), nullptr);
  // Every sink is in the one list, the JSON lines too.
  EXPECT_EQ(make_output_sink(sink_line("json"), factory_clock())->describe(),
            "JSON lines on stdout");
  auto msg = [](const std::string& line) {
    try {
      make_output_sink(sink_line(line), factory_clock());
    } catch (const BoardError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(msg("opengloves pty=yes hand=middle"),
            "test.board:3: sink opengloves: hand=middle is not left or right");
  EXPECT_EQ(msg("opengloves pty=yes hand=left"),
            "test.board:3: sink opengloves: hand=left: the board has no left glove (a source line "
            "says hand=left for one)");
  try {
    make_output_sink(sink_line("opengloves pty=yes"), factory_clock(), core::kBothHands);
    ADD_FAILURE() << "a two-glove port without hand= was taken";
  } catch (const BoardError& e) {
    EXPECT_EQ(std::string(e.what()),
              "test.board:3: sink opengloves: two gloves: say which hand this port serves "
              "(hand=left or hand=right; one port each)");
  }
  EXPECT_EQ(msg("opengloves"),
            "test.board:3: sink opengloves: give exactly one of device= or pty=yes");
  EXPECT_EQ(msg("opengloves pty=yes legacy=maybe"),
            "test.board:3: sink opengloves: legacy=maybe is not yes or no");
  EXPECT_EQ(msg("opengloves pty=yes baud=100000"),
            "test.board:3: sink opengloves: baud=100000 is not a standard rate (9600 19200 38400 "
            "57600 115200 230400 460800 576000 921600)");
  EXPECT_EQ(msg("hid-file path=/tmp/a socket=/tmp/b"),
            "test.board:3: sink hid-file: give exactly one of path= or socket=");
  EXPECT_EQ(
      msg("can-log path=/tmp/x base=0x7FC"),
      "test.board:3: sink can-log: CAN base id 0x7FC leaves no room for its 9 ids in 11 bits");
  EXPECT_EQ(msg("can-log path=/tmp/x fd=maybe"),
            "test.board:3: sink can-log: fd=maybe is not yes or no");
  EXPECT_EQ(msg("can-log path=/tmp/x fd=1"), "test.board:3: sink can-log: fd=1 is not yes or no");
  EXPECT_EQ(msg("can-log path=/tmp/x base=4294967297"),  // was cast to 32 bits
            "test.board:3: sink can-log: base=4294967297 is out of range 0..536870911");
  EXPECT_EQ(msg("hid-gadget manage=yes vid=0x10000"),
            "test.board:3: sink hid-gadget: vid=0x10000 is out of range 0..65535");
  EXPECT_EQ(msg("can-log path=/tmp/x colour=red"),
            "test.board:3: sink can-log: unknown option colour=");
  EXPECT_EQ(msg("hid-gadget manage=yes configfs=/nonexistent")
                .rfind("test.board:3: sink hid-gadget: usb gadget: cannot open configfs", 0),
            0u);
}

}  // namespace
}  // namespace glovebridge::hal::outputs
