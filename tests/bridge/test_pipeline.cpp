#include <gtest/gtest.h>

#include <deque>

#include "glovebridge/hal/clock.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/sim/sim_glove.hpp"
#include "pipeline.hpp"

namespace glovebridge::bridge {

namespace {

// Records every pose it is given.
class CaptureSink final : public hal::PoseSink {
 public:
  explicit CaptureSink(std::vector<hal::Pose>* into) : into_(into) {}
  void publish(const hal::Pose& p) override { into_->push_back(p); }
  hal::SinkStats stats() const override { return {}; }
  std::string describe() const override { return "capture"; }

 private:
  std::vector<hal::Pose>* into_;
};

// A source that replays a fixed script of results, to drive the pipeline
// through a glove loss the way a real USB source reports one.
class ScriptedSource final : public hal::GloveSource {
 public:
  explicit ScriptedSource(std::deque<hal::ReadResult> script) : script_(std::move(script)) {}
  hal::ReadResult read(hal::RawFrame& out, int) override {
    if (script_.empty()) return hal::ReadResult::ended;
    auto r = script_.front();
    script_.pop_front();
    out.counts = {1000, 2000, 2000, 2000, 2000};
    out.t_us = ++t_;
    return r;
  }
  hal::SourceStats stats() const override { return {}; }
  std::string describe() const override { return "scripted"; }

 private:
  std::deque<hal::ReadResult> script_;
  std::uint64_t t_ = 0;
};

}  // namespace

TEST(Pipeline, SimulatedGloveToSinks) {
  hal::ManualClock clock;
  sim::SimGloveConfig cfg;
  cfg.realtime = false;
  cfg.calibration = model::default_model().calibration;
  auto src = std::make_unique<sim::SimGlove>(sim::make_synthetic_cycle(), cfg, clock);
  bridge::Pipeline pipe(std::move(src), model::default_model(), true);
  std::vector<hal::Pose> got;
  pipe.add_sink(std::make_unique<CaptureSink>(&got));
  for (int i = 0; i < 75; ++i) ASSERT_TRUE(pipe.turn(0));
  ASSERT_EQ(got.size(), 75u);
  EXPECT_EQ(got.back().seq, 74u);
  EXPECT_EQ(got.back().motion_count, model::default_model().motions.size());
  EXPECT_TRUE(got.back().status & hal::kStatusDefaultModel);
  EXPECT_GT(got[60].angle_deg[4], 30.0f);  // index PIP bent as the grip closes
}

TEST(Pipeline, GloveLossIsReportedOnceWithTheLastAngles) {
  using R = hal::ReadResult;
  auto src = std::make_unique<ScriptedSource>(
      std::deque<R>{R::frame, R::lost, R::lost, R::timeout, R::frame});
  bridge::Pipeline pipe(std::move(src), model::default_model(), true);
  std::vector<hal::Pose> got;
  pipe.add_sink(std::make_unique<CaptureSink>(&got));
  while (pipe.turn(0)) {
  }
  ASSERT_EQ(got.size(), 3u);  // frame, one loss notice, frame
  EXPECT_TRUE(got[1].status & hal::kStatusSourceLost);
  EXPECT_FALSE(got[1].status & hal::kStatusSourceOk);
  EXPECT_EQ(got[1].angle_deg, got[0].angle_deg);
  EXPECT_TRUE(got[2].status & hal::kStatusSourceOk);
  EXPECT_EQ(pipe.stats().losses, 1u);
}

TEST(Pipeline, ABadModelIsRefusedAndTheOldOneStays) {
  using R = hal::ReadResult;
  auto src = std::make_unique<ScriptedSource>(std::deque<R>{R::frame, R::frame});
  // The paper's method: no filter state, so the same input gives the same angles.
  model::ModelSpec good = model::default_model();
  good.method = model::Method::mixed;
  bridge::Pipeline pipe(std::move(src), good, true);
  std::vector<hal::Pose> got;
  pipe.add_sink(std::make_unique<CaptureSink>(&got));
  pipe.turn(0);
  model::ModelSpec bad = good;
  bad.calibration.gain[2] = 1e6;  // cannot be represented: compile refuses it
  EXPECT_FALSE(pipe.replace_model(bad, false).empty());
  pipe.turn(0);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].angle_deg, got[1].angle_deg);  // same input, same (old) model
  EXPECT_EQ(pipe.stats().model_refusals, 1u);
}

}  // namespace glovebridge::bridge
