#include <gtest/gtest.h>

#include <filesystem>

#include "glovebridge/sim/joint_csv.hpp"
#include "glovebridge/sim/sensor_model.hpp"

namespace glovebridge::sim {

namespace {
const char* kHeader =
    "t,thumb_cmc,thumb_mcp,thumb_ip,index_mcp,index_pip,index_dip,middle_mcp,middle_pip,"
    "middle_dip,ring_mcp,ring_pip,ring_dip,little_mcp,little_pip,little_dip";

std::string row(double t, double v) {
  std::string s = std::to_string(t);
  for (int i = 0; i < 15; ++i) s += "," + std::to_string(v + i);
  return s;
}

std::string error_of(const std::string& text) {
  try {
    sim::parse_joint_csv(text, "S4_x.csv");
  } catch (const sim::RecordingError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(JointCsv, SplitsTrialsAndReadsLabels) {
  std::string text = std::string(kHeader) + ",wrist_pitch,trial,motion\n";
  text += row(0, 1) + ",0,1,grip\n" + row(0.1, 2) + ",0,1,grip\n" + row(0, 3) + ",0,2,pinch\n";
  const auto rec = sim::parse_joint_csv(text, "dir/S4_x.csv");
  EXPECT_EQ(rec.subject, "S4");
  ASSERT_EQ(rec.trials.size(), 2u);
  EXPECT_EQ(rec.trials[0].motion, "grip");
  EXPECT_EQ(rec.trials[0].joints.size(), 2u);
  EXPECT_EQ(rec.trials[1].number, 2);
  EXPECT_EQ(rec.trials[1].first_line, 4);
  EXPECT_DOUBLE_EQ(rec.trials[0].joints[1][14], 16.0);
}

TEST(JointCsv, WithoutTrialColumnTimeRestartStartsATrial) {
  std::string text =
      std::string(kHeader) + "\n" + row(0, 1) + "\n" + row(1, 1) + "\n" + row(0, 1) + "\n";
  EXPECT_EQ(sim::parse_joint_csv(text, "x.csv").trials.size(), 2u);
}

TEST(JointCsv, BadInputNamesFileLineAndColumn) {
  EXPECT_EQ(error_of(""), "S4_x.csv:1: empty file (no header row)");
  EXPECT_EQ(error_of("t,thumb_cmc\n"), "S4_x.csv:1: column thumb_mcp: missing column");
  std::string bad = std::string(kHeader) + "\n" + row(0, 1) + "\n" + row(0.1, 1) + "\n";
  bad.replace(bad.rfind(",15.000000"), 10, ",abc");
  EXPECT_EQ(error_of(bad), "S4_x.csv:3: column little_dip: 'abc' is not a number");
  EXPECT_EQ(error_of(std::string(kHeader) + "\n"), "S4_x.csv:1: no data rows");
  EXPECT_EQ(error_of(std::string(kHeader) + "\n1,2\n"), "S4_x.csv:2: expected 16 cells, found 2");
}

TEST(JointCsv, TrialOutOfIntRangeIsRefusedWithItsLine) {
  // Regression (issue 18, found by fuzzing): 3e9 was cast to int, undefined
  // behaviour; the release build read 1e10 as some other trial.
  const std::string head = std::string(kHeader) + ",trial\n" + row(0, 1) + ",1\n";
  for (const char* v : {"3e9", "1e10", "2147483648", "1000001", "-1", "0", "1.5"})
    EXPECT_EQ(error_of(head + row(0.1, 1) + "," + v + "\n"),
              "S4_x.csv:3: column trial: trial must be a whole number from 1 to 1000000")
        << v;
  EXPECT_EQ(sim::parse_joint_csv(head + row(0.1, 1) + ",1000000\n", "x.csv").trials.size(), 2u);
}

TEST(SensorModel, SensorSpansMcpAndPip) {
  sim::JointVector j{};
  for (int i = 0; i < 15; ++i) j[i] = i + 1;
  const auto s = sim::sensors_from_joints(j);
  EXPECT_EQ(s[0], 2 + 3);    // thumb mcp + ip
  EXPECT_EQ(s[1], 4 + 5);    // index mcp + pip
  EXPECT_EQ(s[4], 13 + 14);  // little mcp + pip
  model::Calibration cal;
  cal.gain.fill(0.1);
  cal.offset.fill(-10);
  const auto c = sim::counts_from_sensors(cal, {-10, 0, 399.5, 1000, -50});
  EXPECT_EQ(c[0], 0);
  EXPECT_EQ(c[1], 100);
  EXPECT_EQ(c[2], 4095);
  EXPECT_EQ(c[3], 4095);  // clamped like a real 12-bit ADC
  EXPECT_EQ(c[4], 0);
}

TEST(JointCsv, ReadsTheSharedRecordings) {
  if (!std::filesystem::is_directory(GLOVEBRIDGE_DATA_DIR)) GTEST_SKIP() << "no shared data";
  const auto recs = sim::read_recordings(GLOVEBRIDGE_DATA_DIR);
  EXPECT_EQ(recs.size(), 35u);
  std::size_t trials = 0;
  for (const auto& r : recs) trials += r.trials.size();
  EXPECT_EQ(trials, 140u);
  EXPECT_EQ(recs.front().subject, "S1");
}

}  // namespace glovebridge::sim
