// The button's calibration with two gloves (board_io.hpp): the hands step on
// the same presses, so they must never part. A glove that gives too few frames
// for a step the other hand took stops both, with nothing changed; two models
// with different motions calibrate eq. 4 alone.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "board_io.hpp"
#include "glovebridge/hal/inputs/button_led.hpp"

namespace glovebridge::bridge {

namespace {

// Presses queued by the test, handed out one per wait().
class QueueButton final : public hal::inputs::Button {
 public:
  explicit QueueButton(std::deque<hal::inputs::ButtonEvent>* events) : events_(events) {}
  std::optional<hal::inputs::ButtonEvent> wait(int) override {
    if (events_->empty()) return std::nullopt;
    auto e = events_->front();
    events_->pop_front();
    return e;
  }
  std::string describe() const override { return "queue"; }

 private:
  std::deque<hal::inputs::ButtonEvent>* events_;
};

// Counts for eq. 4's step k (1..4 at 0, 30, 60, 90 degrees, 5 the grip), or
// a steady reading for a motion step.
hal::RawFrame pose(int step, std::uint64_t t_us) {
  hal::RawFrame f;
  f.t_us = t_us;
  const int angle = step <= 4 ? 30 * (step - 1) : 120;
  for (std::size_t k = 0; k < 5; ++k)
    f.counts[k] = static_cast<std::uint16_t>(step <= 5 ? 600 + 10 * k + 25 * angle : 1500 + k);
  return f;
}

struct Rig {
  std::deque<hal::inputs::ButtonEvent> events;
  bridge::BoardIo io;
  std::uint64_t t = 1'000'000;
  Rig(std::vector<std::string> left, std::vector<std::string> right)
      : io(std::make_unique<QueueButton>(&events), {"left", "right"},
           [l = std::move(left), r = std::move(right)](int h) { return h == 0 ? l : r; }) {}
  // One press, then `ms` of turns at 100 Hz; each hand gets its frames unless
  // starved. Returns the last turn's results with any finished hand.
  bridge::BoardIo::Results step(int k, int ms, bool starve_right = false) {
    events.push_back({true, t});
    bridge::BoardIo::Results any;
    for (int i = 0; i < ms / 10; ++i, t += 10000) {
      const hal::RawFrame f = pose(k, t);
      bridge::BoardIo::Frames frames{&f, starve_right ? nullptr : &f};
      auto r = io.turn(frames, true, t);
      for (int h = 0; h < 2; ++h)
        if (r[static_cast<std::size_t>(h)])
          any[static_cast<std::size_t>(h)] = r[static_cast<std::size_t>(h)];
    }
    return any;
  }
};

}  // namespace

TEST(BoardIo, TwoHandsThatPartStopTogetherWithNothingChanged) {
  const std::vector<std::string> motions = {"grip/screwdriver", "pinch/ziptie"};
  Rig rig(motions, motions);
  rig.step(0, 50);  // the first press starts the flow (its frames are not a step)
  for (int k = 1; k <= 5; ++k) rig.step(k, 1500);
  ASSERT_TRUE(rig.io.calibrating());
  // The right glove gives nothing during the first grasp: it would ask for it
  // again while the left moves on to the second. Both stop instead.
  testing::internal::CaptureStderr();
  const auto r = rig.step(6, 4500, true);
  const std::string said = testing::internal::GetCapturedStderr();
  EXPECT_FALSE(r[0] || r[1]) << "a hand finished with the other one step behind";
  EXPECT_FALSE(rig.io.calibrating());
  EXPECT_NE(said.find("stopped, nothing changed: the right hand's glove gave too few frames"),
            std::string::npos)
      << said;
}

TEST(BoardIo, TwoHandsInStepBothFinishWithTheirMotions) {
  const std::vector<std::string> motions = {"grip/screwdriver", "pinch/ziptie"};
  Rig rig(motions, motions);
  rig.step(0, 50);
  for (int k = 1; k <= 5; ++k) rig.step(k, 1500);
  rig.step(6, 4500);
  const auto r = rig.step(7, 4500);
  ASSERT_TRUE(r[0] && r[1]);
  for (const auto& fin : r) {
    ASSERT_EQ(fin->motions.size(), 2u);
    EXPECT_EQ(fin->motions[1].motion, "pinch/ziptie");
    EXPECT_GE(fin->motions[0].counts.size(), 400u);
    EXPECT_NEAR(fin->cal.gain[0], 1.0 / 25, 1e-3);  // the poses' eq. 4 line
  }
}

TEST(BoardIo, TwoHandsWithDifferentMotionsCalibrateEq4Alone) {
  Rig rig({"grip/screwdriver", "pinch/ziptie"}, {"grip", "pinch", "clamp"});
  testing::internal::CaptureStderr();
  rig.step(0, 50);
  const std::string said = testing::internal::GetCapturedStderr();
  EXPECT_NE(said.find("different motions: the button calibrates eq. 4 alone"), std::string::npos)
      << said;
  bridge::BoardIo::Results r;
  for (int k = 1; k <= 5; ++k) r = rig.step(k, 1500);
  ASSERT_TRUE(r[0] && r[1]);
  EXPECT_TRUE(r[0]->motions.empty());
  EXPECT_TRUE(r[1]->motions.empty());
}

// The page's requests (start, next, abort) drive the same flow as the button:
// the same prompts, the same result from the same frames; a stop leaves
// nothing, says so, and a start while one runs is refused.
TEST(BoardIo, ThePagesRequestsRunTheButtonsFlow) {
  const std::vector<std::string> none;
  Rig rig(none, none);
  EXPECT_FALSE(rig.io.next("page", rig.t));
  EXPECT_FALSE(rig.io.abort("page"));
  ASSERT_TRUE(rig.io.start("page"));
  EXPECT_FALSE(rig.io.start("page"));
  const auto at_step = rig.io.state();
  EXPECT_TRUE(at_step.running);
  EXPECT_EQ(at_step.step, 1);
  EXPECT_EQ(at_step.steps, 5);
  EXPECT_EQ(at_step.phase, "waiting");
  EXPECT_NE(at_step.prompt.find("step 1/5"), std::string::npos) << at_step.prompt;
  BoardIo::Results r;
  for (int k = 1; k <= 5 && !r[0]; ++k) {
    ASSERT_TRUE(rig.io.next("page", rig.t));
    for (int i = 0; i < 150 && !r[0]; ++i, rig.t += 10000) {
      const hal::RawFrame f = pose(k, rig.t);
      r = rig.io.turn({&f, &f}, true, rig.t);
    }
  }
  ASSERT_TRUE(r[0] && r[1]);
  EXPECT_NEAR(r[0]->cal.gain[0], 1.0 / 25, 1e-3);  // the poses' eq. 4 line, as by the button
  EXPECT_FALSE(rig.io.calibrating());

  ASSERT_TRUE(rig.io.start("page"));
  ASSERT_TRUE(rig.io.next("page", rig.t));
  EXPECT_TRUE(rig.io.abort("stopped from the web page"));
  EXPECT_FALSE(rig.io.calibrating());
  EXPECT_EQ(rig.io.state().outcome,
            "calibration stopped, nothing changed: stopped from the web page");
  const hal::RawFrame f = pose(1, rig.t);
  const auto after = rig.io.turn({&f, &f}, true, rig.t);
  EXPECT_FALSE(after[0] || after[1]);
}

}  // namespace glovebridge::bridge
