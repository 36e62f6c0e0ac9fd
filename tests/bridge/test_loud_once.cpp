// Loud, once (issue 18): the bridge says why there is no glove once and again
// when the reason changes, each loss and reconnect with counts, a source that
// rejects most packets; and a stdout whose reader is gone closes the sink.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <sstream>

#include "glovebridge/hal/outputs/json_sink.hpp"
#include "source_reporter.hpp"

namespace glovebridge::bridge {

namespace {

// A source whose state the test sets by hand.
class StateSource final : public hal::GloveSource {
 public:
  hal::ReadResult read(hal::RawFrame&, int) override { return hal::ReadResult::timeout; }
  hal::SourceStats stats() const override { return stats_; }
  std::string describe() const override { return "state"; }
  std::string why_no_glove() const override { return why_; }
  std::string notice() const override { return notice_; }
  hal::SourceStats stats_;
  std::string why_;
  std::string notice_;
};

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(SourceReporter, SaysWhyOnceAndAgainWhenItChanges) {
  std::ostringstream out;
  bridge::SourceReporter r(out);
  StateSource src;
  src.why_ = "/dev/ttyUSB9: No such file or directory";
  for (int i = 0; i < 100; ++i) r.after_turn(src, false);
  EXPECT_EQ(count(out.str(), "no glove: /dev/ttyUSB9: No such file or directory"), 1) << out.str();
  src.why_ = "/dev/ttyUSB9: Permission denied";
  for (int i = 0; i < 100; ++i) r.after_turn(src, false);
  EXPECT_EQ(count(out.str(), "no glove: /dev/ttyUSB9: Permission denied"), 1) << out.str();
  src.why_.clear();
  src.stats_.frames = 1;
  r.after_turn(src, true);
  EXPECT_EQ(count(out.str(), "first frame from the glove"), 1);
}

TEST(SourceReporter, LossAndReconnectWithCounts) {
  std::ostringstream out;
  bridge::SourceReporter r(out);
  StateSource src;
  r.after_turn(src, true);
  for (int k = 1; k <= 3; ++k) {
    src.stats_.losses = static_cast<std::uint64_t>(k);
    src.why_ = "no good packet for 2000 ms";
    r.after_turn(src, false);
    for (int i = 0; i < 10; ++i) r.after_turn(src, false);  // the same reason: said with the loss
    src.why_.clear();
    r.after_turn(src, true);
    r.after_turn(src, true);
  }
  const std::string s = out.str();
  EXPECT_EQ(count(s, "glove lost"), 3) << s;
  EXPECT_NE(s.find("glove lost (loss 3): no good packet for 2000 ms"), std::string::npos) << s;
  EXPECT_EQ(count(s, "no glove:"), 0) << s;
  EXPECT_EQ(count(s, "glove back"), 3) << s;
  EXPECT_NE(s.find("glove back (reconnect 3, losses 3)"), std::string::npos) << s;
}

TEST(SourceReporter, MostPacketsRejectedIsNamedOnce) {
  std::ostringstream out;
  bridge::SourceReporter r(out);
  StateSource src;
  src.stats_.frames = 20;
  src.stats_.malformed = 20;  // 40 seen: too few to judge
  r.after_turn(src, true);
  EXPECT_EQ(out.str().find("rejects most"), std::string::npos);
  src.stats_.malformed = 1467;  // the case: 20 of 1,487 passed
  for (int i = 0; i < 5; ++i) r.after_turn(src, true);
  EXPECT_EQ(count(out.str(), "rejects most packets (1467 of 1487 malformed)"), 1) << out.str();
  EXPECT_NE(out.str().find("checksum or packet layout"), std::string::npos);
}

TEST(SourceReporter, RejectsAreNamedAgainWhenTheyChange) {
  std::ostringstream out;
  bridge::SourceReporter r(out);
  StateSource src;
  src.stats_.malformed = 60;  // a wrong layout: all rejected
  r.after_turn(src, false);
  r.after_turn(src, false);
  EXPECT_EQ(count(out.str(), "rejects most packets (60 of 60 malformed)"), 1) << out.str();
  src.stats_.frames = 100;  // the layout was fixed (or the glove changed): all good
  r.after_turn(src, true);
  EXPECT_EQ(count(out.str(), "packets match again (0 of 100 malformed)"), 1) << out.str();
  src.stats_.malformed = 160;  // and bad again
  r.after_turn(src, true);
  r.after_turn(src, true);
  EXPECT_EQ(count(out.str(), "rejects most packets"), 2) << out.str();
  EXPECT_NE(out.str().find("rejects most packets (100 of 100 malformed)"), std::string::npos);
}

TEST(SourceReporter, TheSourcesNoticeIsSaidOncePerChange) {
  std::ostringstream out;
  bridge::SourceReporter r(out);
  StateSource src;
  r.after_turn(src, false);
  src.notice_ = "checksum XOR of bytes 0-7 detected by the first 8 packets";
  for (int i = 0; i < 10; ++i) r.after_turn(src, true);
  EXPECT_EQ(count(out.str(), "glovebridge: checksum XOR of bytes 0-7 detected"), 1) << out.str();
}

TEST(SourceReporter, AFewRejectsAreNotMost) {
  std::ostringstream out;
  bridge::SourceReporter r(out);
  StateSource src;
  src.stats_.frames = 994;
  src.stats_.malformed = 497;  // 30 % garbage on a good line
  r.after_turn(src, true);
  EXPECT_EQ(out.str().find("rejects most"), std::string::npos);
}

TEST(JsonLinesSink, AReaderThatExitedClosesTheSink) {
  std::signal(SIGPIPE, SIG_IGN);  // as the bridge does: EPIPE instead of death
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  ::close(p[0]);  // `| head -1` has exited
  std::FILE* f = ::fdopen(p[1], "w");
  ASSERT_NE(f, nullptr);
  hal::outputs::JsonLinesSink sink(f, {});
  hal::Pose pose{};
  EXPECT_FALSE(sink.closed());
  sink.publish(pose);
  EXPECT_TRUE(sink.closed());
  EXPECT_EQ(sink.stats().errors, 1u);
  sink.publish(pose);  // no more writes, counted as dropped
  EXPECT_EQ(sink.stats().errors, 1u);
  EXPECT_EQ(sink.stats().dropped, 1u);
  std::fclose(f);
}

TEST(JsonLinesSink, AFullDiskIsAnErrorNotAClosedReader) {
  std::FILE* f = std::fopen("/dev/full", "w");
  if (f == nullptr) GTEST_SKIP() << "no /dev/full";
  hal::outputs::JsonLinesSink sink(f, {});
  hal::Pose pose{};
  sink.publish(pose);
  sink.publish(pose);
  EXPECT_FALSE(sink.closed());  // ENOSPC may pass: the sink keeps trying
  EXPECT_EQ(sink.stats().errors, 2u);
  std::fclose(f);
}

}  // namespace glovebridge::bridge
