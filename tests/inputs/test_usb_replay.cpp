// USB report recordings: the text format and the replay source.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "glovebridge/hal/inputs/usb_replay_source.hpp"
#include "glovebridge/sim/usb_reports.hpp"
#include "temp_dir.hpp"

namespace glovebridge::hal::inputs {

using testing::TempDir;

namespace {
std::string parse_error(const std::string& text) {
  std::istringstream in(text);
  try {
    parse_reports(in, "rec.txt");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ReportFile, RoundTripsThroughTheWriter) {
  TempDir dir;
  glovebridge::sim::ReportGenOptions o;
  o.count = 20;
  o.bad_every = 7;
  auto reports = glovebridge::sim::generate_reports(o);
  glovebridge::sim::write_report_file(dir / "r.txt", reports);
  auto back = read_report_file(dir / "r.txt");
  ASSERT_EQ(back.size(), reports.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].t_us, reports[i].t_us);
    EXPECT_EQ(back[i].bytes, reports[i].bytes);
  }
  EXPECT_EQ(back[6].bytes.size(), 63u);
}

TEST(ReportFile, BadLinesNameTheLine) {
  EXPECT_EQ(parse_error("# ok\n100 00ff\n"), "");
  EXPECT_EQ(parse_error("100 00ff\nabc 00\n"),
            "rec.txt:2: time 'abc' is not a whole number of microseconds");
  EXPECT_EQ(parse_error("\n\n100 0g\n"), "rec.txt:3: bad hex digit at column 6");
  EXPECT_EQ(parse_error("100 0\n"), "rec.txt:1: odd number of hex digits");
  EXPECT_EQ(parse_error("200 00\n100 00\n"), "rec.txt:2: time goes backwards");
  EXPECT_EQ(parse_error("100 00 11\n"), "rec.txt:1: unexpected '11' after the report bytes");
  EXPECT_EQ(parse_error("-5 00\n"), "rec.txt:1: time '-5' is not a whole number of microseconds");
}

TEST(ReplaySource, DropsBadReportsReportsGapsAndEnds) {
  glovebridge::sim::ReportGenOptions o;
  o.count = 30;
  o.bad_every = 10;  // reports 10, 20, 30 are 63 bytes
  o.gap_at = 15;     // 2.5 s of silence before report 15
  ReplayOptions ro;
  ro.realtime = false;
  UsbReplaySource src(glovebridge::sim::generate_reports(o), "gen", ro);
  RawFrame f;
  int frames = 0, lost = 0, before_gap = 0;
  std::uint64_t last_t = 0;
  for (;;) {
    ReadResult r = src.read(f, 0);
    if (r == ReadResult::ended) break;
    if (r == ReadResult::lost) {
      ++lost;
      before_gap = frames;
    }
    if (r == ReadResult::frame) {
      EXPECT_GT(f.t_us, last_t);
      last_t = f.t_us;
      ++frames;
    }
  }
  EXPECT_EQ(frames, 27);
  EXPECT_EQ(lost, 1);
  EXPECT_EQ(before_gap, 14);  // reports 0..14 minus the bad report 9
  EXPECT_EQ(src.stats().malformed, 3u);
  EXPECT_EQ(src.stats().losses, 1u);
  EXPECT_EQ(src.read(f, 0), ReadResult::ended);
}

TEST(ReplaySource, DecodesWhatWasRecorded) {
  std::vector<RecordedReport> recs = {
      {10, glovebridge::sim::make_usb_report({11, 22, 33, 44, 55})}};
  ReplayOptions ro;
  ro.realtime = false;
  ro.loop = true;
  UsbReplaySource src(recs, "one", ro);
  RawFrame f;
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(src.read(f, 0), ReadResult::frame);
    EXPECT_EQ(f.counts, (std::array<std::uint16_t, 5>{11, 22, 33, 44, 55}));
  }
}

}  // namespace glovebridge::hal::inputs
