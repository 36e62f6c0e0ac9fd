// The HID write policy against real descriptors: a SOCK_SEQPACKET socketpair
// (one report per record, EAGAIN when full, like /dev/hidgN with a report in
// flight), a Unix datagram socket (the simulator's socket stand-in) and a file.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <span>
#include <vector>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/outputs/hid_sink.hpp"
#include "glovebridge/hal/outputs/output_factory.hpp"
#include "port_faults.hpp"
#include "test_poses.hpp"

namespace glovebridge::hal::outputs {
namespace {

struct Pair {
  int writer = -1, reader = -1;
  Pair() {
    int sv[2];
    EXPECT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK, 0, sv), 0);
    writer = sv[0];
    reader = sv[1];
    const int small = 4096;  // a small queue: fills after a few reports
    ::setsockopt(writer, SOL_SOCKET, SO_SNDBUF, &small, sizeof small);
  }
  ~Pair() {
    if (reader >= 0) ::close(reader);
  }
  // Reads every queued record.
  std::vector<std::vector<std::uint8_t>> drain() const {
    std::vector<std::vector<std::uint8_t>> out;
    std::uint8_t buf[256];
    for (;;) {
      const ssize_t n = ::read(reader, buf, sizeof buf);
      if (n <= 0) break;
      out.emplace_back(buf, buf + n);
    }
    return out;
  }
};

std::vector<hid::DecodedPose> poses_in(const std::vector<std::vector<std::uint8_t>>& records) {
  std::vector<hid::DecodedPose> out;
  for (const auto& r : records) {
    const auto d = hid::decode_report(r);
    EXPECT_FALSE(std::holds_alternative<hid::DecodeError>(d));
    if (const auto* p = std::get_if<hid::DecodedPose>(&d)) out.push_back(*p);
  }
  return out;
}

TEST(HidSink, SendsBothReportsPerPose) {
  Pair pair;
  ManualClock clock;
  HidSink sink(make_fd_report_port(pair.writer, "socketpair"), clock);
  for (std::uint32_t n = 0; n < 3; ++n) sink.publish(testing::make_pose(n));
  const auto recs = pair.drain();
  ASSERT_EQ(recs.size(), 6u);
  EXPECT_EQ(recs[0].size(), hid::kPoseReportSize);
  EXPECT_EQ(recs[1].size(), hid::kCurlReportSize);
  EXPECT_EQ(sink.stats().sent, 3u);
  EXPECT_EQ(sink.stats().dropped, 0u);
}

TEST(HidSink, BusyPortKeepsOnlyTheNewestPoseAndCountsTheRest) {
  Pair pair;
  ManualClock clock;
  HidSink sink(make_fd_report_port(pair.writer, "socketpair"), clock);
  const std::uint32_t total = 500;  // far more than the queue holds
  for (std::uint32_t n = 0; n < total; ++n) sink.publish(testing::make_pose(n));
  EXPECT_GT(sink.counters().busy, 0u) << "the socketpair never filled: the test proves nothing";
  EXPECT_TRUE(sink.pending());
  const auto first = poses_in(pair.drain());
  sink.poll();  // the reader made room: the pending newest pose goes now
  const auto rest = poses_in(pair.drain());
  ASSERT_FALSE(rest.empty());
  EXPECT_EQ(rest.back().seq, total - 1) << "the newest pose must be the one that waited";
  const auto s = sink.stats();
  EXPECT_EQ(s.sent, first.size() + rest.size());
  EXPECT_EQ(s.sent + s.dropped, total);
  EXPECT_EQ(s.errors, 0u);
  // What went out is in order and never repeated.
  std::vector<hid::DecodedPose> all = first;
  all.insert(all.end(), rest.begin(), rest.end());
  for (std::size_t i = 1; i < all.size(); ++i) EXPECT_GT(all[i].seq, all[i - 1].seq);
}

TEST(HidSink, TwoHandsOnABusyPortNeitherReplacesTheOther) {
  // Both gloves' poses to one node: while the host is slow, each hand keeps its
  // own newest pose, and once there is room both go (left as reports 3 and 4).
  Pair pair;
  ManualClock clock;
  HidSink sink(make_fd_report_port(pair.writer, "socketpair"), clock);
  const std::uint32_t total = 400;
  for (std::uint32_t n = 0; n < total; ++n) {
    Pose p = testing::make_pose(n);
    p.hand = n % 2 ? core::Hand::left : core::Hand::right;
    sink.publish(p);
  }
  EXPECT_GT(sink.counters().busy, 0u) << "the socketpair never filled: the test proves nothing";
  auto all = poses_in(pair.drain());
  for (int i = 0; i < 4 && sink.pending(); ++i) {
    sink.poll();
    const auto more = poses_in(pair.drain());
    all.insert(all.end(), more.begin(), more.end());
  }
  EXPECT_FALSE(sink.pending());
  std::vector<hid::DecodedPose> right, left;
  for (const auto& p : all) (p.hand == core::Hand::left ? left : right).push_back(p);
  ASSERT_FALSE(right.empty());
  ASSERT_FALSE(left.empty());
  EXPECT_EQ(right.back().seq, total - 2) << "the right hand's newest pose must have waited";
  EXPECT_EQ(left.back().seq, total - 1) << "the left hand's newest pose must have waited";
  for (const auto& p : left) EXPECT_EQ(p.seq % 2, 1u);
  for (const auto& p : right) EXPECT_EQ(p.seq % 2, 0u);
  EXPECT_EQ(sink.stats().sent + sink.stats().dropped, total);
}

TEST(HidSink, AFasterHandDoesNotStarveTheOther) {
  // A slow host (one report taken every other publish) and a right hand that
  // publishes three times as often: the left hand still gets its turns.
  Pair pair;
  ManualClock clock;
  HidSink sink(make_fd_report_port(pair.writer, "socketpair"), clock);
  for (std::uint32_t n = 0; n < 2000; ++n) sink.publish(testing::make_pose(n));  // fill the queue
  pair.drain();
  sink.poll();
  std::vector<hid::DecodedPose> got;
  std::uint8_t buf[256];
  for (std::uint32_t n = 0; n < 400; ++n) {
    Pose p = testing::make_pose(10000 + n);
    p.hand = n % 4 == 3 ? core::Hand::left : core::Hand::right;
    sink.publish(p);
    // The host takes one report every other publish: slower than the right
    // hand alone makes them.
    const ssize_t k = n % 2 ? ::read(pair.reader, buf, sizeof buf) : 0;
    if (k > 0) {
      const auto d =
          hid::decode_report(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(k)));
      if (const auto* q = std::get_if<hid::DecodedPose>(&d)) got.push_back(*q);
    }
  }
  EXPECT_GT(sink.counters().busy, 0u) << "the socketpair never filled: the test proves nothing";
  int left = 0, right = 0;
  for (const auto& p : got) (p.hand == core::Hand::left ? left : right)++;
  std::cout << "slow host: " << right << " right and " << left << " left poses out\n";
  EXPECT_GE(left, 20) << "the left hand was starved (" << right << " right poses out)";
  EXPECT_GE(right, 20);
}

TEST(HidSink, WaitsQuietlyWithoutAHostAndResumes) {
  Pair pair;
  ManualClock clock;
  auto script = std::make_shared<testing::FaultScript>();
  script->write_errors = {ESHUTDOWN, ESHUTDOWN, ESHUTDOWN, ESHUTDOWN};
  HidSink sink(std::make_unique<testing::FaultyReportPort>(
                   make_fd_report_port(pair.writer, "socketpair"), script),
               clock);
  for (std::uint32_t n = 0; n < 4; ++n) sink.publish(testing::make_pose(n));
  EXPECT_EQ(sink.state(), HidLinkState::waiting_for_host);
  EXPECT_EQ(sink.stats().errors, 0u);
  EXPECT_EQ(sink.counters().host_waits, 1u);
  EXPECT_EQ(sink.stats().sent, 0u);
  sink.poll();  // the host enabled the function: the newest pose goes
  EXPECT_EQ(sink.state(), HidLinkState::streaming);
  const auto got = poses_in(pair.drain());
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].seq, 3u);
  EXPECT_EQ(sink.stats().dropped, 3u);
}

TEST(HidSink, VanishedNodeIsReopenedAtTheInterval) {
  Pair pair;
  ManualClock clock;
  auto script = std::make_shared<testing::FaultScript>();
  HidSink sink(std::make_unique<testing::FaultyReportPort>(
                   make_fd_report_port(pair.writer, "socketpair"), script),
               clock, 1'000'000);
  script->write_errors = {ENODEV};  // the gadget was removed under us
  script->open_errors = {ENOENT};   // the first reopen finds no node yet
  sink.publish(testing::make_pose(0));
  EXPECT_EQ(sink.state(), HidLinkState::port_gone);
  EXPECT_EQ(sink.stats().errors, 1u);
  clock.advance_us(500'000);
  sink.poll();  // too early: no reopen attempt
  EXPECT_EQ(script->open_errors.size(), 1u);
  clock.advance_us(600'000);
  sink.poll();  // attempt, fails with ENOENT
  EXPECT_EQ(sink.state(), HidLinkState::port_gone);
  clock.advance_us(1'000'000);
  sink.publish(testing::make_pose(1));
  EXPECT_EQ(sink.state(), HidLinkState::streaming);
  EXPECT_EQ(sink.counters().reopens, 1u);
  const auto got = poses_in(pair.drain());
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].seq, 1u);
}

std::string temp_path(const std::string& stem) {
  return ::testing::TempDir() + "/" + stem + "-" + std::to_string(::getpid());
}

// The clock the factory's sinks keep (the bridge passes its own).
const Clock& factory_clock() {
  static const MonotonicClock clock;
  return clock;
}

BoardEntry sink_line(const std::string& line) {
  return parse_board("board t\nsource x\nsink " + line + "\n", "test.board").entries.back();
}

TEST(HidFileStandIn, FileHoldsReportsBackToBackForTheRealDecoder) {
  const std::string path = temp_path("hid-reports.bin");
  std::remove(path.c_str());
  {
    auto sink = make_output_sink(sink_line("hid-file path=" + path), factory_clock());
    ASSERT_NE(sink, nullptr);
    for (std::uint32_t n = 0; n < 50; ++n) sink->publish(testing::make_pose(n));
    EXPECT_EQ(sink->stats().sent, 50u);
  }
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  std::size_t at = 0, poses = 0, curls = 0;
  while (at < bytes.size()) {
    const std::size_t n = hid::report_size(bytes[at]);
    ASSERT_GT(n, 0u) << "byte " << at;
    ASSERT_LE(at + n, bytes.size());
    const auto d = hid::decode_report(std::span(bytes).subspan(at, n));
    if (const auto* p = std::get_if<hid::DecodedPose>(&d)) {
      const Pose want = testing::make_pose(static_cast<std::uint32_t>(poses));
      EXPECT_EQ(p->seq, want.seq);
      EXPECT_NEAR(p->angle_deg[9], want.angle_deg[9], 0.006f);
      ++poses;
    } else {
      ASSERT_TRUE(std::holds_alternative<hid::DecodedCurl>(d));
      ++curls;
    }
    at += n;
  }
  EXPECT_EQ(poses, 50u);
  EXPECT_EQ(curls, 50u);
  std::remove(path.c_str());
}

TEST(HidFileStandIn, DatagramSocketFillsUpLikeABusyEndpoint) {
  const std::string path = temp_path("hid.sock");
  ::unlink(path.c_str());
  const int rx = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", path.c_str());
  ASSERT_EQ(::bind(rx, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  auto sink = make_output_sink(sink_line("hid-file socket=" + path), factory_clock());
  ASSERT_NE(sink, nullptr);
  const std::uint32_t total = 3000;  // more than a datagram queue holds
  for (std::uint32_t n = 0; n < total; ++n) sink->publish(testing::make_pose(n));
  std::uint8_t buf[128];
  std::vector<std::uint32_t> seqs;
  auto drain = [&] {
    ssize_t n;
    while ((n = ::recv(rx, buf, sizeof buf, 0)) > 0) {
      const auto d =
          hid::decode_report(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)));
      ASSERT_FALSE(std::holds_alternative<hid::DecodeError>(d));
      if (const auto* p = std::get_if<hid::DecodedPose>(&d)) seqs.push_back(p->seq);
    }
  };
  drain();
  sink->poll();
  drain();
  const auto s = sink->stats();
  EXPECT_GT(s.dropped, 0u) << "the socket never filled: the test proves nothing";
  EXPECT_EQ(s.sent, seqs.size());
  EXPECT_EQ(s.sent + s.dropped, total);
  ASSERT_FALSE(seqs.empty());
  EXPECT_EQ(seqs.back(), (total - 1) & 0xffff);
  ::close(rx);
  ::unlink(path.c_str());
}

}  // namespace
}  // namespace glovebridge::hal::outputs
