// The CAN frame layout and the candump log format.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "glovebridge/hal/outputs/can_codec.hpp"
#include "glovebridge/hal/outputs/candump.hpp"
#include "glovebridge/hal/outputs/finger_curl.hpp"
#include "test_poses.hpp"

namespace glovebridge::hal::outputs {
namespace {

void expect_same(const can::DecodedPose& d, const Pose& p) {
  EXPECT_EQ(d.seq, p.seq & 0xffff);
  EXPECT_EQ(d.status, p.status);
  EXPECT_EQ(d.motion_count, p.motion_count);
  for (int j = 0; j < kJoints; ++j) EXPECT_NEAR(d.angle_deg[j], p.angle_deg[j], 0.0051f) << j;
  for (int m = 0; m < p.motion_count; ++m) EXPECT_NEAR(d.ratio[m], p.ratio[m], 0.0026f) << m;
  for (int f = 0; f < kFingers; ++f) EXPECT_NEAR(d.curl[f], finger_curl(p, f), 0.0026f) << f;
  EXPECT_EQ(d.gesture, p.gesture);
  EXPECT_EQ(d.buttons, p.buttons);
  EXPECT_EQ(d.fingers_open, p.fingers_open);
  EXPECT_EQ(d.fingers_closed, p.fingers_closed);
}

std::optional<can::DecodedPose> feed_all(can::Decoder& dec, const can::FrameSet& fs) {
  std::optional<can::DecodedPose> out;
  for (int i = 0; i < fs.count; ++i) {
    std::string err;
    auto r = dec.feed(fs.frames[i], &err);
    EXPECT_TRUE(err.empty()) << err;
    if (r) {
      EXPECT_FALSE(out.has_value()) << "two poses from one frame set";
      out = r;
    }
  }
  return out;
}

TEST(CanCodec, ClassicFramesRoundTrip) {
  can::Layout l;
  can::Decoder dec(l);
  for (std::uint32_t n = 0; n < 300; ++n) {
    const Pose p = testing::make_pose(n, 1 + static_cast<int>(n % 8));
    const auto fs = can::encode_pose(p, l);
    EXPECT_EQ(fs.count, p.motion_count > 4 ? 8 : 7);  // fingers, mix 2, gestures, status
    EXPECT_EQ(fs.frames[fs.count - 1].id, l.base_id) << "status frame must be last";
    const auto d = feed_all(dec, fs);
    ASSERT_TRUE(d.has_value()) << n;
    expect_same(*d, p);
  }
  EXPECT_EQ(dec.stats().poses, 300u);
  EXPECT_EQ(dec.stats().incomplete, 0u);
}

TEST(CanCodec, FdSingleFrameRoundTripsWithExtendedIds) {
  can::Layout l{0x18FF0000u, true, true, true};
  can::Decoder dec(l);
  for (std::uint32_t n = 0; n < 100; ++n) {
    const Pose p = testing::make_pose(n, 1 + static_cast<int>(n % 8));
    const auto fs = can::encode_pose(p, l);
    ASSERT_EQ(fs.count, 1);
    EXPECT_TRUE(fs.frames[0].fd);
    EXPECT_TRUE(fs.frames[0].brs);
    EXPECT_EQ(fs.frames[0].len, 64);
    EXPECT_EQ(fs.frames[0].id, l.base_id + can::kFdPoseOffset);
    const auto d = feed_all(dec, fs);
    ASSERT_TRUE(d.has_value());
    EXPECT_TRUE(d->fd);
    expect_same(*d, p);
  }
}

TEST(CanCodec, DocumentedBytesOfAFingerFrame) {
  Pose p;
  p.seq = 0x1A2;
  p.angle_deg[3] = 90.0f;  // index mcp: 9000 = 0x2328
  p.angle_deg[4] = -1.0f;  // index pip: -100 = 0xFF9C
  p.angle_deg[5] = 35.0f;  // index dip: 3500 = 0x0DAC
  const auto fs = can::encode_pose(p, can::Layout{});
  const CanFrame& f = fs.frames[1];  // index
  EXPECT_EQ(f.id, 0x302u);
  const std::uint8_t want[8] = {0x28,
                                0x23,
                                0x9C,
                                0xFF,
                                0xAC,
                                0x0D,
                                static_cast<std::uint8_t>(curl_to_int(finger_curl(p, 1), 200)),
                                0xA2};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(f.data[i], want[i]) << "byte " << i;
}

TEST(CanCodec, DocumentedBytesOfTheGestureFrame) {
  Pose p;
  p.seq = 0x1A2;
  p.gesture = 3;  // index and middle open
  p.buttons = kButtonPinch;
  p.fingers_open = 0b00110;
  p.fingers_closed = 0b11001;
  const auto fs = can::encode_pose(p, can::Layout{});
  const CanFrame& f = fs.frames[fs.count - 2];  // just before the status frame
  EXPECT_EQ(f.id, 0x307u);
  const std::uint8_t want[8] = {3, 2, 0b00110, 0b11001, 0, 0, 0, 0xA2};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(f.data[i], want[i]) << "byte " << i;
  p.gesture = -1;
  EXPECT_EQ(can::encode_pose(p, can::Layout{}).frames[fs.count - 2].data[0], 0xFF);
  // A gesture byte out of range is malformed, named by its offset.
  can::Decoder dec{can::Layout{}};
  CanFrame bad = f;
  bad.data[0] = 16;
  std::string err;
  EXPECT_FALSE(dec.feed(bad, &err).has_value());
  EXPECT_EQ(err.rfind("byte 0:", 0), 0u) << err;
  EXPECT_EQ(dec.stats().malformed, 1u);
}

TEST(CanCodec, AMissingFingerFrameMakesThePoseIncomplete) {
  can::Layout l;
  can::Decoder dec(l);
  auto fs = can::encode_pose(testing::make_pose(5), l);
  for (int i = 0; i < fs.count; ++i) {
    if (i == 2) continue;  // middle finger lost on the bus
    EXPECT_FALSE(dec.feed(fs.frames[i]).has_value());
  }
  EXPECT_EQ(dec.stats().incomplete, 1u);
  // The next whole pose decodes again.
  EXPECT_TRUE(feed_all(dec, can::encode_pose(testing::make_pose(6), l)).has_value());
}

TEST(CanCodec, MalformedFramesAreSkippedAndCounted) {
  can::Layout l;
  can::Decoder dec(l);
  CanFrame f;
  f.id = 0x301;
  f.len = 5;
  std::string err;
  EXPECT_FALSE(dec.feed(f, &err).has_value());
  EXPECT_NE(err.find("expected 8"), std::string::npos) << err;
  f.len = 8;
  f.data[0] = 0xFF;
  f.data[1] = 0x7F;  // 32767 centidegrees
  EXPECT_FALSE(dec.feed(f, &err).has_value());
  EXPECT_EQ(err.rfind("byte 0:", 0), 0u) << err;
  CanFrame other;
  other.id = 0x123;
  dec.feed(other);
  EXPECT_EQ(dec.stats().malformed, 2u);
  EXPECT_EQ(dec.stats().foreign, 1u);
}

// More than 8 motions is refused in both layouts, naming the count's byte.
TEST(CanCodec, AMotionCountAboveEightIsMalformedInEitherLayout) {
  for (const bool fd : {false, true}) {
    can::Layout l;
    l.fd = fd;
    can::Decoder dec(l);
    auto fs = can::encode_pose(testing::make_pose(7, 3), l);
    CanFrame& last = fs.frames[fs.count - 1];  // the status frame, or the FD pose
    last.data[fd ? 33 : 3] = 9;
    std::string err;
    for (int i = 0; i < fs.count; ++i) EXPECT_FALSE(dec.feed(fs.frames[i], &err).has_value());
    EXPECT_EQ(err, fd ? "byte 33: motion count above 8" : "byte 3: motion count above 8");
    EXPECT_EQ(dec.stats().malformed, 1u);
  }
}

TEST(CanCodec, EachHandHasItsOwnBase) {
  can::Layout l;  // right 0x300, left 0x310
  can::Decoder right(l), left(l, core::Hand::left);
  for (std::uint32_t n = 0; n < 50; ++n) {
    Pose p = testing::make_pose(n, 1 + static_cast<int>(n % 8));
    p.hand = n % 2 ? core::Hand::left : core::Hand::right;
    const auto fs = can::encode_pose(p, l);
    const std::uint32_t base = n % 2 ? 0x310u : 0x300u;
    for (int k = 0; k < fs.count; ++k) {
      EXPECT_GE(fs.frames[static_cast<std::size_t>(k)].id, base);
      EXPECT_LT(fs.frames[static_cast<std::size_t>(k)].id, base + can::kIdSpan);
    }
    const auto mine = feed_all(n % 2 ? left : right, fs);
    ASSERT_TRUE(mine.has_value()) << n;
    EXPECT_EQ(mine->hand, p.hand);
    expect_same(*mine, p);
    EXPECT_FALSE(feed_all(n % 2 ? right : left, fs).has_value()) << "the other hand's decoder";
  }
  EXPECT_EQ(right.stats().poses, 25u);
  EXPECT_EQ(left.stats().poses, 25u);
  EXPECT_GT(right.stats().foreign, 0u);
  can::Layout overlap;
  overlap.left_base_id = 0x308;  // 0x308..0x310 overlaps 0x300..0x308
  EXPECT_THROW(can::check_layout(overlap), std::invalid_argument);
  overlap.left_base_id = 0x309;
  EXPECT_NO_THROW(can::check_layout(overlap));
  // The default left base: above the right hand's, below it at the top of the ids.
  EXPECT_EQ(can::default_left_base(0x300, false), 0x310u);
  EXPECT_EQ(can::default_left_base(0x7E7, false), 0x7F7u);
  EXPECT_EQ(can::default_left_base(0x7F0, false), 0x7E0u);
  EXPECT_EQ(can::default_left_base(0x7F0, true), 0x800u);
  can::Layout top{0x7F0, false, false, false, can::default_left_base(0x7F0, false)};
  EXPECT_NO_THROW(can::check_layout(top));
}

TEST(CanCodec, LayoutMustFitTheIdWidth) {
  EXPECT_THROW(can::check_layout({0x7F8, false, false, false}), std::invalid_argument);
  EXPECT_NO_THROW(can::check_layout({0x7F7, false, false, false}));
  EXPECT_NO_THROW(can::check_layout({0x7F8, true, false, false}));
}

TEST(Candump, FormatsAndParsesClassicExtendedAndFd) {
  CandumpRecord r;
  r.t_us = 1436509052249713ull;
  r.iface = "vcan0";
  r.frame.id = 0x123;
  r.frame.len = 4;
  r.frame.data = {0x11, 0x22, 0x33, 0x44};
  EXPECT_EQ(format_candump(r), "(1436509052.249713) vcan0 123#11223344");
  r.frame.extended = true;
  r.frame.id = 0x18FF0008;
  EXPECT_EQ(format_candump(r), "(1436509052.249713) vcan0 18FF0008#11223344");
  r.frame.fd = true;
  r.frame.brs = true;
  r.frame.len = 12;
  EXPECT_EQ(format_candump(r), "(1436509052.249713) vcan0 18FF0008##1112233440000000000000000");
  CandumpRecord back;
  std::string err;
  ASSERT_TRUE(parse_candump(format_candump(r), back, err)) << err;
  EXPECT_EQ(back.t_us, r.t_us);
  EXPECT_EQ(back.iface, "vcan0");
  EXPECT_EQ(back.frame.id, r.frame.id);
  EXPECT_TRUE(back.frame.extended && back.frame.fd && back.frame.brs);
  EXPECT_EQ(back.frame.len, 12);
  EXPECT_EQ(back.frame.data, r.frame.data);
  // candump's own padding: ten digits of seconds, six of microseconds, three
  // hex digits of a standard id; a time past ten digits is not cut.
  r.t_us = 5;
  r.frame = CanFrame{};
  r.frame.id = 0x7;
  EXPECT_EQ(format_candump(r), "(0000000000.000005) vcan0 007#");
  r.t_us = 123456789012345678ull;
  EXPECT_EQ(format_candump(r), "(123456789012.345678) vcan0 007#");
}

// The log's line writer keeps the seconds' text between lines: each line is
// still exactly write_candump's, over times that stay within a second, cross
// one, jump back, and grow past ten digits of seconds.
TEST(Candump, LineWriterWritesWhatWriteCandumpWrites) {
  std::mt19937_64 rng(20261223);
  CandumpLineWriter writer("vcan0"), long_name("an_interface_name_past_twenty");
  std::vector<char> a(candump_room(29)), b(candump_room(29));
  std::uint64_t t = 1436509052249713ull;
  for (int i = 0; i < 20000; ++i) {
    switch (rng() % 5) {
      case 0:
        t += rng() % 3000000;
        break;  // across seconds
      case 1:
        t -= std::min<std::uint64_t>(t, rng() % 5000000);
        break;  // back
      case 2:
        t = rng() >> (rng() % 64);
        break;  // anywhere, any width
      default:
        t += rng() % 20000;
        break;  // a frame's lines
    }
    CanFrame f;
    f.extended = rng() % 2;
    f.id = static_cast<std::uint32_t>(rng());
    f.fd = rng() % 3 == 0;
    f.brs = f.fd && rng() % 2;
    f.len = static_cast<std::uint8_t>(f.fd ? 12 : rng() % 9);
    for (auto& byte : f.data) byte = static_cast<std::uint8_t>(rng());
    char* end_a = writer.write(a.data(), t, f);
    char* end_b = write_candump(b.data(), t, "vcan0", f);
    ASSERT_EQ(std::string(a.data(), end_a), std::string(b.data(), end_b)) << t;
    end_a = long_name.write(a.data(), t, f);
    end_b = write_candump(b.data(), t, "an_interface_name_past_twenty", f);
    ASSERT_EQ(std::string(a.data(), end_a), std::string(b.data(), end_b)) << t;
  }
}

TEST(Candump, BadLinesNameTheColumn) {
  CandumpRecord r;
  std::string err;
  EXPECT_FALSE(parse_candump("1436509052.249713 vcan0 123#11", r, err));
  EXPECT_EQ(err, "column 1: expected '(' starting the timestamp");
  EXPECT_FALSE(parse_candump("(1436509052.2497) vcan0 123#11", r, err));
  EXPECT_EQ(err.rfind("column 17:", 0), 0u) << err;
  EXPECT_FALSE(parse_candump("(1436509052.249713) vcan0 1234#11", r, err));
  EXPECT_EQ(err, "column 27: identifier must have 3 or 8 hex digits");
  EXPECT_FALSE(parse_candump("(1436509052.249713) vcan0 123#1G", r, err));
  EXPECT_EQ(err, "column 32: bad hex digit in the data");
  EXPECT_FALSE(parse_candump("(1436509052.249713) vcan0 123#112233445566778899", r, err));
  EXPECT_FALSE(parse_candump("(1436509052.249713) vcan0 123##0112233445566778899", r, err));
  EXPECT_NE(err.find("not a valid CAN FD length"), std::string::npos) << err;
  EXPECT_FALSE(parse_candump("(1436509052.249713) vcan0 123#R", r, err));
}

}  // namespace
}  // namespace glovebridge::hal::outputs
