#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/clock.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/sim/sim_glove.hpp"

namespace glovebridge::sim {

TEST(SimGlove, SyntheticCycleReachesEveryKeyMotion) {
  auto motion = sim::make_synthetic_cycle(2.0);
  EXPECT_EQ(motion->label(0.5), "grip");
  EXPECT_EQ(motion->label(2.5), "pinch");
  EXPECT_EQ(motion->label(4.5), "clamp");
  sim::JointVector open{}, closed{};
  motion->at(0.0, open);
  motion->at(1.0, closed);             // middle of the hold
  EXPECT_GT(closed[4], open[4] + 50);  // index pip bends in a grip
}

TEST(SimGlove, PacesFramesByTheClockAndInvertsEquation4) {
  hal::ManualClock clock;
  sim::SimGloveConfig cfg;
  cfg.calibration = model::default_model().calibration;
  sim::SimGlove glove(sim::make_synthetic_cycle(), cfg, clock);
  hal::RawFrame f;
  EXPECT_EQ(glove.read(f, 0), hal::ReadResult::frame);    // frame 0 is due at once
  EXPECT_EQ(glove.read(f, 0), hal::ReadResult::timeout);  // frame 1 is due after 1/75 s
  clock.advance_us(13334);
  EXPECT_EQ(glove.read(f, 0), hal::ReadResult::frame);
  EXPECT_EQ(f.t_us, 13333u);
  const auto s = sim::sensors_from_joints(glove.last_joints());
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(cfg.calibration.gain[i] * f.counts[i] + cfg.calibration.offset[i], s[i],
                cfg.calibration.gain[i]);
}

TEST(SimGlove, PlaysARecordingThenEnds) {
  const auto dir = std::filesystem::temp_directory_path() / "gb_sim_play";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "rec.csv").string();
  {
    std::ofstream f(path);
    f << "t,thumb_cmc,thumb_mcp,thumb_ip,index_mcp,index_pip,index_dip,middle_mcp,middle_pip,"
         "middle_dip,ring_mcp,ring_pip,ring_dip,little_mcp,little_pip,little_dip\n";
    for (int k = 0; k <= 10; ++k) {
      f << k * 0.01;
      for (int j = 0; j < 15; ++j) f << "," << k * 10;
      f << "\n";
    }
  }
  const auto board =
      hal::parse_board("board t\nsource sim-play realtime=no file=" + path + "\n", "t");
  hal::ManualClock clock;
  auto src = sim::make_sim_source(board.source(), model::default_model().calibration, clock);
  ASSERT_TRUE(src);
  hal::RawFrame f;
  int frames = 0;
  while (src->read(f, 0) == hal::ReadResult::frame) ++frames;
  EXPECT_EQ(frames, 8);  // 0.1 s at 75 Hz: t = 0, 1/75, ..., 7/75
  EXPECT_EQ(src->read(f, 0), hal::ReadResult::ended);
  std::filesystem::remove_all(dir);
}

TEST(SimGlove, FactoryRefusesBadOptionsWithTheLine) {
  hal::ManualClock clock;
  const auto cal = model::default_model().calibration;
  auto b = hal::parse_board("board t\nsource sim-synthetic rate_hz=-3\n", "t.board");
  EXPECT_THROW(sim::make_sim_source(b.source(), cal, clock), hal::BoardError);
  b = hal::parse_board("board t\nsource sim-synthetic colour=red\n", "t.board");
  EXPECT_THROW(sim::make_sim_source(b.source(), cal, clock), hal::BoardError);
  b = hal::parse_board("board t\nsource 5dt-usb-hidraw\n", "t.board");
  EXPECT_EQ(sim::make_sim_source(b.source(), cal, clock), nullptr);
}

TEST(SimGlove, FactoryRefusesOutOfRangeValuesNamingTheLine) {
  // Issue 18: each used to be accepted (period_s=0 silently became 0.1 s, nan
  // noise passed `< 0`, 1e-7 Hz passed `> 0`, seed=-1 became 2^64 - 1).
  hal::ManualClock clock;
  const auto cal = model::default_model().calibration;
  auto refusal = [&](const std::string& options) {
    const auto b = hal::parse_board("board t\nsource sim-synthetic " + options + "\n", "t.board");
    try {
      sim::make_sim_source(b.source(), cal, clock);
    } catch (const hal::BoardError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal("period_s=0"),
            "t.board:2: source sim-synthetic: period_s=0 is out of range 0.1..3600");
  EXPECT_EQ(refusal("period_s=nan"),
            "t.board:2: source sim-synthetic: period_s=nan is not a finite number");
  EXPECT_EQ(refusal("noise_deg=nan"),
            "t.board:2: source sim-synthetic: noise_deg=nan is not a finite number");
  EXPECT_EQ(refusal("noise_deg=-1"),
            "t.board:2: source sim-synthetic: noise_deg=-1 is out of range 0..90");
  EXPECT_EQ(refusal("rate_hz=1e-7"),
            "t.board:2: source sim-synthetic: rate_hz=1e-7 is out of range 1..10000");
  EXPECT_EQ(refusal("rate_hz=1e999"),
            "t.board:2: source sim-synthetic: rate_hz=1e999 is not a finite number");
  EXPECT_EQ(refusal("seed=-1"),
            "t.board:2: source sim-synthetic: seed=-1 is not a non-negative integer");
  EXPECT_EQ(refusal("seed=18446744073709551616"),
            "t.board:2: source sim-synthetic: seed=18446744073709551616 is out of range "
            "0..18446744073709551615");
  EXPECT_EQ(refusal("realtime=0"), "t.board:2: source sim-synthetic: realtime=0 is not yes or no");
  EXPECT_EQ(
      refusal("period_s=0.1 noise_deg=90 rate_hz=10000 seed=18446744073709551615 realtime=no"),
      "accepted");  // the bounds themselves are in range
}

TEST(Boards, SimBoardLoads) {
  const auto b = hal::load_board(std::string(GLOVEBRIDGE_BOARDS_DIR) + "/sim.board");
  EXPECT_EQ(b.name, "sim");
  EXPECT_EQ(b.source().type, "sim-synthetic");
}

}  // namespace glovebridge::sim
