// The natural method's motion filter (core/mix_filter.cpp): a belief over the
// motions that sums to one, follows the nearest motion, ignores one odd frame
// and restarts on the open hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/core/mix_filter.hpp"
#include "natural_test.hpp"

namespace glovebridge::core {

using namespace natural_test;

TEST(MotionFilter, SumsToOneAndFollowsTheNearestMotion) {
  core::MixFilter p{q(10), core::Fixed<30>::from_raw(static_cast<std::int32_t>(0.95 * (1 << 30)))};
  core::NaturalState st;
  core::Ratios r{};
  for (int k = 0; k < 50; ++k) {
    core::filter_mix(p, distances({5, 30, 40}), kFar, 3, st, r);
    st.primed = true;
    ASSERT_EQ(sum(r, 3), 65536);
  }
  EXPECT_GT(r[0].raw, r[1].raw);
  EXPECT_GT(r[0].raw, 60000);
}

TEST(MotionFilter, OneOddFrameDoesNotFlipTheMotion) {
  // Hysteresis: after a long grip, one frame nearer clamp leaves grip on top;
  // a held change of motion moves the belief within a few frames.
  core::MixFilter p{q(10), core::Fixed<30>::from_raw(static_cast<std::int32_t>(0.99 * (1 << 30)))};
  core::NaturalState st;
  core::Ratios r{};
  for (int k = 0; k < 100; ++k) {
    core::filter_mix(p, distances({3, 12}), kFar, 2, st, r);
    st.primed = true;
  }
  core::filter_mix(p, distances({12, 3}), kFar, 2, st, r);
  EXPECT_GT(r[0].raw, r[1].raw) << "one odd frame flipped the motion";
  int frames = 1;
  while (r[1].raw <= r[0].raw && frames < 100) {
    core::filter_mix(p, distances({12, 3}), kFar, 2, st, r);
    ++frames;
  }
  EXPECT_LE(frames, 10);
  EXPECT_GE(frames, 2);
}

TEST(MotionFilter, OpenHandRestartsAStickyBelief) {
  // stay 0.9999: after a long grasp of motion 0 the belief hardly moves when
  // the next grasp (motion 1) starts, unless the hand passes the open pose.
  core::MixFilter p{q(20),
                    core::Fixed<30>::from_raw(static_cast<std::int32_t>(0.9999 * (1 << 30)))};
  p.open = {q(10), q(10), q(10), q(10), q(10)};
  p.reset_d2 = std::int64_t{25} << 32;  // radius 5 degrees
  const core::Sensors closed = {q(100), q(120), q(130), q(120), q(100)};
  core::Sensors open = p.open;
  open[2] = q(13);  // 3 degrees from the open pose: inside the radius
  core::Sensors edge = p.open;
  edge[0] = q(15.5);  // 5.5 degrees: outside
  EXPECT_TRUE(core::hand_open(p, open));
  EXPECT_FALSE(core::hand_open(p, edge));
  EXPECT_FALSE(core::hand_open(p, closed));
  auto frames_to_switch = [&](bool pass_open) {
    core::NaturalState st;
    core::Ratios r{};
    for (int k = 0; k < 500; ++k) {
      core::filter_mix(p, distances({10, 20}), closed, 2, st, r);
      st.primed = true;
    }
    if (pass_open) {
      core::filter_mix(p, distances({2, 2}), open, 2, st, r);
      EXPECT_EQ(r[0].raw, 32768) << "the open hand restarts from an even belief";
      EXPECT_EQ(r[1].raw, 32768);
    }
    int frames = 0;
    do {
      core::filter_mix(p, distances({20, 10}), closed, 2, st, r);
      ++frames;
    } while (r[1].raw <= r[0].raw && frames < 1000);
    return frames;
  };
  const int with_reset = frames_to_switch(true);
  const int without = frames_to_switch(false);
  EXPECT_LE(with_reset, 2);
  EXPECT_GT(without, 10 * with_reset) << "the contrast that makes the reset matter";
  p.reset_d2 = 0;  // no reset: the open pose is a frame like any other
  EXPECT_FALSE(core::hand_open(p, open));
}

TEST(MotionFilter, RestartGivesEachKeyMotionTheSameShare) {
  // Two variants of harness among three key motions: the restart gives each
  // key motion 1/3 (each harness variant 1/6), not each variant 1/4.
  auto spec = natural_model(4, -50, 150);
  spec.motions[0].name = "harness/tied";
  spec.motions[1].name = "harness/untied";
  spec.motions[2].name = "grip";
  spec.motions[3].name = "pinch";
  spec.mix = {400.0, 0.9999, 0.0};
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok()) << res.errors.front();
  const core::MixFilter& p = res.model.mix;
  std::int64_t total = 0;
  for (int k = 0; k < 4; ++k) total += p.restart[k];
  EXPECT_EQ(total, std::int64_t{1} << 30);
  EXPECT_NEAR(p.restart[0] / 1073741824.0, 1.0 / 6, 1e-9);
  EXPECT_NEAR(p.restart[2] / 1073741824.0, 1.0 / 3, 1e-9);
  core::NaturalState st;
  core::Ratios r{};
  core::filter_mix(p, distances({10, 10, 10, 10}), kFar, 4, st, r);
  EXPECT_EQ(sum(r, 4), 65536);
  EXPECT_NEAR(r[0].raw + r[1].raw, 65536 / 3, 2) << "harness starts with 1/3, not 1/2";
  EXPECT_NEAR(r[2].raw, 65536 / 3, 2);
  EXPECT_NEAR(r[3].raw, 65536 / 3, 2);
  // With no evidence either way the transitions keep the belief where it
  // restarted (a change of motion is a draw from the weights).
  st.primed = true;
  for (int k = 0; k < 2000; ++k) core::filter_mix(p, distances({10, 10, 10, 10}), kFar, 4, st, r);
  EXPECT_NEAR(r[0].raw, 65536 / 6, 4);
  EXPECT_NEAR(r[3].raw, 65536 / 3, 4);
  // Without variants the weights are even, and the core keeps its even path.
  for (int k = 0; k < 4; ++k) {
    spec.motions[k].name = "m";  // appended: GCC 12's false -Wrestrict at -O3
    spec.motions[k].name += std::to_string(k);
  }
  const auto even = model::compile(spec);
  ASSERT_TRUE(even.ok());
  for (int k = 0; k < 4; ++k) EXPECT_EQ(even.model.mix.restart[k], 0);
  core::NaturalState st2;
  core::filter_mix(even.model.mix, distances({10, 10, 10, 10}), kFar, 4, st2, r);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(r[k].raw, 16384);
}

TEST(MotionFilter, InverseDistanceWouldFlipAtOnce) {
  // The contrast that makes the test above mean something: eq. 5 has no memory.
  core::Ratios r{};
  core::mix_ratios(distances({12, 3}), 2, r);
  EXPECT_GT(r[1].raw, r[0].raw);
}

}  // namespace glovebridge::core
