// The table-driven serial framer against hand-built byte streams: every model's
// layout, split reads, noise, header bytes inside data, bad checksums.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "glovebridge/hal/inputs/serial_framer.hpp"

namespace glovebridge::hal::inputs {

namespace {

using Bytes = std::vector<std::uint8_t>;

// DG5 wired packet, checksum = 8-bit sum (or XOR) of bytes 0..7, as in the table.
Bytes dg5(std::array<std::uint8_t, 5> f, bool xor_sum = false, std::uint8_t pitch = 10,
          std::uint8_t roll = 20) {
  Bytes p = {0x80, f[0], f[1], f[2], f[3], f[4], pitch, roll};
  std::uint8_t c = 0;
  for (auto b : p)
    c = xor_sum ? static_cast<std::uint8_t>(c ^ b) : static_cast<std::uint8_t>(c + b);
  p.push_back(c);
  return p;
}

std::vector<RawFrame> frame_all(SerialFramer& fr, const Bytes& stream, std::size_t chunk) {
  std::vector<RawFrame> out;
  for (std::size_t i = 0; i < stream.size(); i += chunk) {
    fr.push(stream.data() + i, std::min(chunk, stream.size() - i));
    RawFrame f;
    while (fr.next(f)) out.push_back(f);
  }
  return out;
}

std::uint16_t s12(std::uint8_t v) { return static_cast<std::uint16_t>((v * 4095 + 127) / 255); }

}  // namespace

TEST(SerialLayout, BuiltinTableIsConsistent) {
  for (const auto& l : builtin_layouts()) {
    if (!l.complete()) {
      EXPECT_EQ(l.model, "dg5-ultra");  // the one layout that is not public
      EXPECT_EQ(l.baud, 115200);
      EXPECT_FALSE(l.verified);
      continue;
    }
    EXPECT_EQ(validate_layout(l), "") << l.model;
  }
  ASSERT_TRUE(find_layout("dg5"));
  EXPECT_EQ(find_layout("dg5")->baud, 19200);
  EXPECT_EQ(find_layout("dg5-wireless")->baud, 9600);
  EXPECT_EQ(find_layout("dg16")->length, 36u);
  EXPECT_EQ(find_layout("nope"), nullptr);
}

TEST(SerialLayout, ValidateNamesTheProblem) {
  PacketLayout l = *find_layout("dg5");
  l.finger_offset[4] = 9;
  EXPECT_EQ(validate_layout(l), "a finger field lies outside the packet");
  l = *find_layout("dg5");
  l.checksum_to = 9;
  EXPECT_EQ(validate_layout(l), "the checksum covers its own byte");
  l = *find_layout("dg5");
  l.header.clear();
  EXPECT_EQ(validate_layout(l), "no header bytes");
  EXPECT_THROW(SerialFramer{*find_layout("dg5-ultra")}, std::invalid_argument);
}

TEST(SerialFramer, Dg5GoodStreamInEveryChunkSize) {
  Bytes stream;
  std::vector<std::array<std::uint8_t, 5>> sent;
  for (int i = 0; i < 20; ++i) {
    std::array<std::uint8_t, 5> f{static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i * 12),
                                  0, 255, static_cast<std::uint8_t>(255 - i)};
    sent.push_back(f);
    auto p = dg5(f);
    stream.insert(stream.end(), p.begin(), p.end());
  }
  for (std::size_t chunk : {1u, 2u, 5u, 9u, 13u, 1000u}) {
    SerialFramer fr(*find_layout("dg5"));
    auto got = frame_all(fr, stream, chunk);
    ASSERT_EQ(got.size(), sent.size()) << chunk;
    for (std::size_t i = 0; i < got.size(); ++i)
      for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(got[i].counts[k], s12(sent[i][k]));
    EXPECT_EQ(fr.stats().skipped_bytes, 0u);
    EXPECT_EQ(fr.stats().checksum_failures, 0u);
    EXPECT_EQ(fr.stats().resyncs, 0u);
  }
}

TEST(SerialFramer, EightBitScalesToFullTwelveBitRange) {
  SerialFramer fr(*find_layout("dg5"));
  auto got = frame_all(fr, dg5({0, 1, 128, 254, 255}), 100);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].counts, (std::array<std::uint16_t, 5>{0, 16, 2056, 4079, 4095}));
}

TEST(SerialFramer, HeaderByteInsideDataDoesNotConfuseIt) {
  // Finger values equal to the 0x80 header, and a stream that starts mid-packet.
  Bytes stream = {0x80, 0x80, 0x80};  // tail of a packet we joined late
  for (int i = 0; i < 10; ++i) {
    auto p = dg5({0x80, 0x80, static_cast<std::uint8_t>(i + 1), 0x80, 0x80});
    stream.insert(stream.end(), p.begin(), p.end());
  }
  SerialFramer fr(*find_layout("dg5"));
  auto got = frame_all(fr, stream, 4);
  ASSERT_EQ(got.size(), 10u);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(got[static_cast<std::size_t>(i)].counts[0], s12(0x80));
    EXPECT_EQ(got[static_cast<std::size_t>(i)].counts[2], s12(static_cast<std::uint8_t>(i + 1)));
  }
  // The three leading 0x80s were candidates whose checksums failed, each one
  // dropped a single byte, then the framer locked on.
  EXPECT_EQ(fr.stats().skipped_bytes, 3u);
  EXPECT_EQ(fr.stats().checksum_failures, 3u);
}

TEST(SerialFramer, BadChecksumIsCountedAndTheNextPacketRecovered) {
  auto a = dg5({1, 2, 3, 4, 5}), b = dg5({6, 7, 8, 9, 10}), c = dg5({11, 12, 13, 14, 15});
  b[8] ^= 0x01;
  Bytes stream;
  for (auto* p : {&a, &b, &c}) stream.insert(stream.end(), p->begin(), p->end());
  SerialFramer fr(*find_layout("dg5"));
  auto got = frame_all(fr, stream, 3);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].counts[0], s12(1));
  EXPECT_EQ(got[1].counts[0], s12(11));
  EXPECT_EQ(fr.stats().checksum_failures, 1u);
  EXPECT_EQ(fr.stats().resyncs, 1u);
  EXPECT_EQ(fr.stats().skipped_bytes, 9u);  // the bad packet, byte by byte
}

TEST(SerialFramer, ChecksumKindIsWhatIsConfigured) {
  Bytes stream;
  for (int i = 0; i < 5; ++i) {
    auto p = dg5({static_cast<std::uint8_t>(i + 1), 2, 3, 4, 5}, /*xor=*/true);
    stream.insert(stream.end(), p.begin(), p.end());
  }
  PacketLayout sum = *find_layout("dg5");
  SerialFramer fr_sum(sum);
  EXPECT_EQ(frame_all(fr_sum, stream, 7).size(), 0u);  // XOR packets fail the sum
  EXPECT_GE(fr_sum.stats().checksum_failures, 5u);
  PacketLayout x = sum;
  x.checksum = Checksum::xor8;
  SerialFramer fr_xor(x);
  EXPECT_EQ(frame_all(fr_xor, stream, 7).size(), 5u);
  EXPECT_EQ(fr_xor.stats().checksum_failures, 0u);
}

TEST(SerialFramer, ChecksumVariantIsDetectedFromTheFirstPackets) {
  // The case: a glove using XOR against the default (sum) layout used
  // to pass 20 of 1,487 packets and say nothing. Unfixed by a board, the
  // framer takes the variant the first packets match.
  Bytes stream;
  for (int i = 0; i < 40; ++i) {
    auto p = dg5({static_cast<std::uint8_t>(i + 1), 2, 3, 4, 5}, /*xor=*/true);
    stream.insert(stream.end(), p.begin(), p.end());
  }
  const PacketLayout& row = *find_layout("dg5");
  ASSERT_TRUE(row.detect_checksum);
  SerialFramer fr(row);
  const auto frames = frame_all(fr, stream, 5);
  // The first packets pass only the XOR; once 8 did, it is the checksum.
  EXPECT_EQ(frames.size(), 40u - SerialFramer::kDetectAfter + 1);
  EXPECT_EQ(fr.layout().checksum, Checksum::xor8);
  EXPECT_NE(fr.checksum_note().find("XOR of bytes 0-7 detected"), std::string::npos)
      << fr.checksum_note();
  EXPECT_EQ(frames.back().counts[0], s12(40));

  // The same glove with the header left out of the XOR (bytes 1-7).
  Bytes no_header;
  for (int i = 0; i < 20; ++i) {
    Bytes p = {0x80, static_cast<std::uint8_t>(i), 9, 8, 7, 6, 5, 4};
    std::uint8_t c = 0;
    for (std::size_t k = 1; k < p.size(); ++k) c = static_cast<std::uint8_t>(c ^ p[k]);
    p.push_back(c);
    no_header.insert(no_header.end(), p.begin(), p.end());
  }
  SerialFramer fr2(row);
  EXPECT_EQ(frame_all(fr2, no_header, 9).size(), 20u - SerialFramer::kDetectAfter + 1);
  EXPECT_NE(fr2.checksum_note().find("XOR of bytes 1-7 detected"), std::string::npos)
      << fr2.checksum_note();

  // A glove using the configured sum: confirmed, every packet passes.
  Bytes sum;
  for (int i = 0; i < 20; ++i) {
    auto p = dg5({static_cast<std::uint8_t>(i), 2, 3, 4, 5});
    sum.insert(sum.end(), p.begin(), p.end());
  }
  SerialFramer fr3(row);
  EXPECT_EQ(frame_all(fr3, sum, 9).size(), 20u);
  EXPECT_NE(fr3.checksum_note().find("8-bit sum of bytes 0-7 confirmed"), std::string::npos)
      << fr3.checksum_note();

  // A board that fixes the checksum (checksum=sum) keeps it: the XOR glove is
  // then rejected (and the bridge says so: "rejects most packets").
  PacketLayout fixed = row;
  fixed.detect_checksum = false;
  SerialFramer fr4(fixed);
  EXPECT_EQ(frame_all(fr4, stream, 5).size(), 0u);
  EXPECT_EQ(fr4.checksum_note(), "");
  EXPECT_GE(fr4.stats().checksum_failures, 40u);
}

TEST(SerialFramer, PadByteAfterPacketsIsSkippedSilently) {
  Bytes stream;
  for (int i = 0; i < 6; ++i) {
    auto p = dg5({9, 9, 9, 9, static_cast<std::uint8_t>(i)});
    stream.insert(stream.end(), p.begin(), p.end());
    stream.push_back(0x55);
  }
  SerialFramer fr(*find_layout("dg5"));
  EXPECT_EQ(frame_all(fr, stream, 5).size(), 6u);
  EXPECT_EQ(fr.stats().pads, 6u);
  EXPECT_EQ(fr.stats().skipped_bytes, 0u);
  EXPECT_EQ(fr.stats().resyncs, 0u);
}

TEST(SerialFramer, WirelessNeedsItsCapabilityByte) {
  auto w = [](std::uint8_t v, std::uint8_t cap) {
    Bytes p = dg5({v, v, v, v, v});
    p.push_back(cap);
    return p;
  };
  Bytes stream;
  for (auto p : {w(1, 0x01), w(2, 0x40), w(3, 0x33), w(4, 0x01)})
    stream.insert(stream.end(), p.begin(), p.end());
  SerialFramer fr(*find_layout("dg5-wireless"));
  auto got = frame_all(fr, stream, 10);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[2].counts[0], s12(4));
  EXPECT_EQ(fr.stats().check_failures, 1u);
}

TEST(SerialFramer, Dg16BigEndianWordsAndInfoPackets) {
  auto d16 = [](std::uint16_t base) {
    Bytes p = {'<', 'D'};
    for (int s = 0; s < 16; ++s) {
      const auto v = static_cast<std::uint16_t>(base + s);
      p.push_back(static_cast<std::uint8_t>(v >> 8));
      p.push_back(static_cast<std::uint8_t>(v));
    }
    p.push_back(0);
    p.push_back('>');
    return p;
  };
  Bytes stream = {'<', 'I', 1, 2, 1, 1, 0};  // info packet first
  auto a = d16(1000), b = d16(3000);
  stream.insert(stream.end(), a.begin(), a.end());
  stream.insert(stream.end(), {'<', 'I', 1, 2, 1, 1, 0});
  stream.insert(stream.end(), b.begin(), b.end());
  SerialFramer fr(*find_layout("dg16"));
  auto got = frame_all(fr, stream, 11);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].counts, (std::array<std::uint16_t, 5>{1000, 1003, 1006, 1009, 1012}));
  EXPECT_EQ(got[1].counts[4], 3012);
  EXPECT_EQ(fr.stats().others, 2u);
  EXPECT_EQ(fr.stats().skipped_bytes, 0u);
}

TEST(SerialFramer, RandomGarbageBetweenPacketsWithoutHeaderBytes) {
  // Garbage that never contains 0x80: every real packet must come through, and
  // every garbage byte must be counted as skipped.
  std::mt19937 rng(42);
  Bytes stream;
  std::size_t garbage = 0;
  const int n = 500;
  for (int i = 0; i < n; ++i) {
    auto p = dg5({static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), 1, 2, 3});
    stream.insert(stream.end(), p.begin(), p.end());
    const int k = static_cast<int>(rng() % 6);
    for (int j = 0; j < k; ++j) {
      auto b = static_cast<std::uint8_t>(rng());
      if (b == 0x80) b = 0x81;
      if (b == 0x55 && j == 0) b = 0x56;  // a lone 0x55 right after a packet is the pad, not noise
      stream.push_back(b);
      ++garbage;
    }
  }
  SerialFramer fr(*find_layout("dg5"));
  EXPECT_EQ(frame_all(fr, stream, 17).size(), static_cast<std::size_t>(n));
  EXPECT_EQ(fr.stats().skipped_bytes, garbage);
  EXPECT_EQ(fr.stats().checksum_failures, 0u);
}

TEST(SerialFramer, RandomGarbageWithHeaderBytesLosesLittleAndNeverStalls) {
  // Fully random garbage can hold 0x80 and even a checksum-valid fake packet;
  // the framer must still recover nearly every real packet and buffer no more
  // than one packet's worth of bytes.
  std::mt19937 rng(7);
  Bytes stream;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    auto p = dg5({static_cast<std::uint8_t>(i), 2, 3, 4, 5});
    stream.insert(stream.end(), p.begin(), p.end());
    if (rng() % 4 == 0)
      for (int j = static_cast<int>(rng() % 12); j > 0; --j)
        stream.push_back(static_cast<std::uint8_t>(rng()));
  }
  SerialFramer fr(*find_layout("dg5"));
  std::size_t got = 0;
  for (std::size_t i = 0; i < stream.size(); i += 64) {
    fr.push(stream.data() + i, std::min<std::size_t>(64, stream.size() - i));
    RawFrame f;
    while (fr.next(f)) ++got;
    EXPECT_LT(fr.buffered(), 9u);
  }
  EXPECT_GE(got, static_cast<std::size_t>(n * 0.98));
  EXPECT_LE(got, static_cast<std::size_t>(n + n / 50));
  EXPECT_GT(fr.stats().resyncs, 0u);
  EXPECT_GT(fr.stats().checksum_failures, 0u);
}

TEST(SerialFramer, ALeftDg5sFingersComeLittleFirst) {
  // A left wired DG5 sends little..thumb; once the glove is known to be a left
  // one (its info block, or the board's hand=), the frame is thumb..little.
  const Bytes left_packet = dg5({250, 200, 100, 50, 10});  // little first
  PacketLayout l = *find_layout("dg5");
  l.detect_checksum = false;
  ASSERT_TRUE(l.left_little_first);
  SerialFramer fr(l);
  fr.set_left_glove(true);
  auto got = frame_all(fr, left_packet, 3);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].counts,
            (std::array<std::uint16_t, 5>{s12(10), s12(50), s12(100), s12(200), s12(250)}));
  fr.set_left_glove(false);  // a right glove: the bytes are thumb first
  got = frame_all(fr, left_packet, 9);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].counts[0], s12(250));
  // left_order=thumb-first: a board that says its left glove is not reversed.
  l.left_little_first = false;
  SerialFramer as_is(l);
  as_is.set_left_glove(true);
  got = frame_all(as_is, left_packet, 9);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].counts[0], s12(250));
}

TEST(SerialFramer, TheWirelessDg5SaysItsHandInEveryPacket) {
  PacketLayout l = *find_layout("dg5-wireless");
  l.detect_checksum = false;
  SerialFramer fr(l);  // no set_left_glove: the capability byte decides
  Bytes right = dg5({10, 50, 100, 200, 250});
  right.push_back(0x01);
  Bytes left = dg5({250, 200, 100, 50, 10});
  left.push_back(0x40);
  Bytes stream = right;
  stream.insert(stream.end(), left.begin(), left.end());
  const auto got = frame_all(fr, stream, 4);
  ASSERT_EQ(got.size(), 2u);
  const std::array<std::uint16_t, 5> want{s12(10), s12(50), s12(100), s12(200), s12(250)};
  EXPECT_EQ(got[0].counts, want);
  EXPECT_EQ(got[1].counts, want);
}

}  // namespace glovebridge::hal::inputs
