// The board's calibration with the motions (issue 15, must-hold 4): what the
// button flow captured becomes the hand's model, stored in its file, and a
// capture that cannot be used changes nothing, in memory or on disk.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/model_file.hpp"
#include "glovebridge/model/user_motions.hpp"
#include "hand_run.hpp"
#include "steady_glove.hpp"

namespace glovebridge::bridge {

namespace {

using testing::SteadyGlove;
using testing::temp_path;

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A grasp as the glove reads it: 300 frames at 75 Hz from an open hand to a
// closing one, each motion closing its own fingers most.
model::MotionCapture grasp(const std::string& name, int which) {
  model::MotionCapture c;
  c.motion = name;
  for (int i = 0; i < 300; ++i) {
    c.t_us.push_back(5'000'000 + static_cast<std::uint64_t>(i) * 13333);
    std::array<std::uint16_t, 5> v{};
    for (int f = 0; f < 5; ++f)
      v[static_cast<std::size_t>(f)] =
          static_cast<std::uint16_t>(900 + i * (f == which ? 7 : 3) + 40 * f);
    c.counts.push_back(v);
  }
  return c;
}

}  // namespace

TEST(UserCalibration, CapturedMotionsBecomeTheStoredTrajectories) {
  const std::string file = temp_path("user-calibration.gbm");
  model::write_model_file(file, model::default_model());
  bridge::HandRun hand(core::Hand::right, file, "default", false);
  hand.start(std::make_unique<SteadyGlove>());
  ASSERT_TRUE(hand.pipe().turn(0));

  model::Calibration cal;
  cal.gain = {0.09, 0.1, 0.11, 0.1, 0.095};
  cal.offset = {-90, -100, -110, -95, -100};
  std::vector<model::MotionCapture> caps;
  const auto& motions = model::default_model().motions;
  for (std::size_t p = 0; p < motions.size(); ++p)
    caps.push_back(grasp(motions[p].name, static_cast<int>(p % 5)));
  std::ostringstream log;
  hand.apply_calibration(cal, caps, log);
  EXPECT_NE(log.str().find("and 5 motions: grip/screwdriver"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("applied and stored in " + file), std::string::npos) << log.str();

  const model::ModelSpec want = model::with_user_motions(model::default_model(), cal, caps);
  const model::ModelSpec stored = model::read_model_file(file);
  ASSERT_EQ(stored.motions.size(), want.motions.size());
  for (std::size_t p = 0; p < want.motions.size(); ++p) {
    const auto& a = stored.motions[p];
    const auto& b = want.motions[p];
    ASSERT_EQ(a.trajectory.size(), 32u);
    for (std::size_t k = 0; k < b.trajectory.size(); ++k)
      for (int f = 0; f < 5; ++f)
        EXPECT_DOUBLE_EQ(a.trajectory[k][static_cast<std::size_t>(f)],
                         b.trajectory[k][static_cast<std::size_t>(f)]);
    // The first point is the first frame through the new eq. 4 line, the last
    // the last frame: the capture is the user's grasp, start to end.
    EXPECT_NEAR(a.trajectory.front()[0], cal.gain[0] * caps[p].counts.front()[0] + cal.offset[0],
                1e-9);
    EXPECT_NEAR(a.trajectory.back()[4], cal.gain[4] * caps[p].counts.back()[4] + cal.offset[4],
                1e-9);
    // The joint maps stay the population's.
    EXPECT_EQ(a.map.bias, model::default_model().motions[p].map.bias);
  }
  EXPECT_EQ(stored.calibration.gain, cal.gain);
  EXPECT_EQ(hand.running().motions[0].trajectory, want.motions[0].trajectory);
}

TEST(UserCalibration, AnUnusableCaptureChangesNothing) {
  const std::string file = temp_path("user-calibration-bad.gbm");
  model::write_model_file(file, model::default_model());
  const std::string before = file_text(file);
  bridge::HandRun hand(core::Hand::right, file, "default", false);
  hand.start(std::make_unique<SteadyGlove>());
  model::Calibration cal = model::default_model().calibration;
  cal.gain[0] *= 1.1;

  std::vector<model::MotionCapture> caps = {grasp("grip/screwdriver", 1), grasp("wave", 2)};
  std::ostringstream log;
  hand.apply_calibration(cal, caps, log);
  EXPECT_NE(log.str().find("refused, keeping the old one: capture of 'wave': not one of the "
                           "model's motions"),
            std::string::npos)
      << log.str();
  caps = {grasp("grip/screwdriver", 1)};
  caps[0].counts.resize(1);
  caps[0].t_us.resize(1);
  hand.apply_calibration(cal, caps, log);
  EXPECT_NE(log.str().find("capture of 'grip/screwdriver': 1 frames"), std::string::npos)
      << log.str();
  EXPECT_EQ(file_text(file), before);
  EXPECT_EQ(hand.running().calibration.gain, model::default_model().calibration.gain);
  EXPECT_EQ(hand.running().motions[0].trajectory, model::default_model().motions[0].trajectory);
}

}  // namespace glovebridge::bridge
