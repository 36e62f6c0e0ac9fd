// The natural method's stages in the fixed-point core: e^-x, the motion
// filter, the 1-euro smoothing, the joint maps and their ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/core/exp_fixed.hpp"
#include "glovebridge/core/natural.hpp"
#include "glovebridge/model/compile.hpp"
#include "test_models.hpp"

using namespace glovebridge;

namespace {

core::Q16 q(double v) {
  return core::Q16::from_raw(static_cast<std::int32_t>(std::lround(v * 65536)));
}

core::Distances distances(std::initializer_list<double> deg) {
  core::Distances l{};
  int i = 0;
  for (double d : deg) l[i++] = static_cast<std::uint32_t>(std::lround(d * 65536));
  return l;
}

// S far from any open hand: the filters below have no reset (reset_d2 0).
const core::Sensors kFar{};

// A natural-method model over curved trajectories, every joint's range lo..hi.
model::ModelSpec natural_model(int motions, double lo, double hi) {
  auto spec = test_models::curved_model(motions, 8, 1);
  spec.method = model::Method::natural;
  spec.angle_min.fill(lo);
  spec.angle_max.fill(hi);
  return spec;
}

std::int32_t sum(const core::Ratios& r, int n) {
  std::int32_t s = 0;
  for (int i = 0; i < n; ++i) s += r[i].raw;
  return s;
}

}  // namespace

TEST(ExpFixed, MatchesExpAcrossItsRange) {
  double worst_rel = 0;
  for (std::uint32_t x = 0; x < (13u << 16); x += 97) {
    const double want = std::exp(-(x / 65536.0));
    const double got = core::exp_neg_q30(x) / 1073741824.0;
    EXPECT_NEAR(got, want, 5e-6 * want + 1e-9) << x;  // interpolation plus rounding
    if (want > 1e-3) worst_rel = std::max(worst_rel, std::fabs(got - want) / want);
  }
  EXPECT_LT(worst_rel, 5e-6);
  EXPECT_EQ(core::exp_neg_q30(0), 1u << 30);
  EXPECT_EQ(core::exp_neg_q30(UINT32_MAX), 0u);
}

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

TEST(Smoothing, StillHandIsQuietAndAStepIsFollowed) {
  model::ModelSpec spec;
  spec.smooth = {true, 75.0, 1.0, 0.2, 1.0};
  spec.motions.resize(1);
  spec.motions[0].name = "m";
  spec.motions[0].trajectory = {{0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}};
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  const core::Smoothing& p = res.model.smooth;
  core::NaturalState st;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 2.0);
  double raw_sq = 0, out_sq = 0, prev_raw = 0, prev_out = 0;
  for (int k = 0; k < 600; ++k) {
    core::Sensors s{};
    for (auto& v : s) v = q(100 + noise(rng));
    const double raw = core::to_double(s[1]);
    core::smooth_sensors(p, st, s);
    st.primed = true;
    const double out = core::to_double(s[1]);
    if (k > 50) {
      raw_sq += (raw - prev_raw) * (raw - prev_raw);
      out_sq += (out - prev_out) * (out - prev_out);
    }
    prev_raw = raw;
    prev_out = out;
  }
  EXPECT_LT(std::sqrt(out_sq / 549), 0.25 * std::sqrt(raw_sq / 549));
  // A 60-degree movement: 90 % covered within 3 frames.
  int frames = 0;
  double out = 0;
  while (frames < 20) {
    core::Sensors s{};
    for (auto& v : s) v = q(160);
    core::smooth_sensors(p, st, s);
    out = core::to_double(s[1]);
    ++frames;
    if (out >= 100 + 0.9 * 60) break;
  }
  EXPECT_LE(frames, 3) << "reached " << out;
}

TEST(JointMap, SquareTermsAddToTheAffineMap) {
  // angle_j = 10 + j * (S_index / 100)^2 - 0.5 (S_little / 100)^2, nothing else.
  auto spec = natural_model(1, -100, 300);
  for (int j = 0; j < model::kJoints; ++j) {
    spec.motions[0].map.w[j] = {};
    spec.motions[0].map.bias[j] = 10;
    spec.motions[0].map.w2[j] = {0, static_cast<double>(j), 0, 0, -0.5};
  }
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  core::Estimator est(res.model);
  core::Output out;
  for (const core::Counts& c :
       {core::Counts{2000, 3000, 100, 900, 4000}, core::Counts{0, 500, 2600, 1200, 50}}) {
    est.step(c, out);
    const double si = core::to_double(out.s[1]) / 100, sl = core::to_double(out.s[4]) / 100;
    for (int j = 0; j < model::kJoints; ++j)
      EXPECT_NEAR(core::to_double(out.angle[j]), 10 + j * si * si - 0.5 * sl * sl, 2e-3) << j;
  }
}

TEST(JointMap, VariantsShareAMapAndTheBlendIsTheSame) {
  // Motions 0 and 1 (variants of one key motion) have the same map, motion 2
  // its own: compiled, two maps. The same model with the shared map stored
  // twice (as before maps were shared) gives every output bit for bit.
  auto spec = natural_model(3, -60, 200);
  spec.motions[0].name = "grip/box";
  spec.motions[1].name = "grip/can";
  spec.motions[2].name = "pinch";
  for (int j = 0; j < model::kJoints; ++j) {
    spec.motions[0].map.bias[j] = 3 + 0.25 * j;
    spec.motions[0].map.w[j] = {0.3, -0.2, 0.45, 0.1 * (j % 3), 0.05};
    spec.motions[2].map.bias[j] = -4 + j;
    spec.motions[2].map.w[j] = {0.1, 0.5, -0.1, 0.2, 0.3 - 0.02 * j};
  }
  spec.motions[1].map = spec.motions[0].map;
  spec.mix = {100.0, 0.999, 0.0};
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok()) << res.errors.front();
  const core::Model& shared = res.model;
  ASSERT_EQ(shared.map_count, 2);
  EXPECT_EQ(shared.map_of[0], 0);
  EXPECT_EQ(shared.map_of[1], 0);
  EXPECT_EQ(shared.map_of[2], 1);
  core::Model twice = shared;
  twice.map_count = 3;
  twice.map[2] = shared.map[1];
  twice.map[1] = shared.map[0];
  twice.map_of = {0, 1, 2};
  core::Estimator a(shared), b(twice);
  core::Output oa, ob;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> count(0, 4095);
  for (int frame = 0; frame < 3000; ++frame) {
    core::Counts c{};
    for (auto& v : c) v = static_cast<std::uint16_t>(count(rng));
    a.step(c, oa);
    b.step(c, ob);
    for (int j = 0; j < model::kJoints; ++j) ASSERT_EQ(oa.angle[j].raw, ob.angle[j].raw) << frame;
    for (int p = 0; p < 3; ++p) ASSERT_EQ(oa.ratio[p].raw, ob.ratio[p].raw) << frame;
  }
}

TEST(JointMap, RangesHoldEveryJointAndFlagIt) {
  auto spec = natural_model(2, -10, 100);
  for (auto& m : spec.motions)
    for (int j = 0; j < model::kJoints; ++j) {
      m.map.w[j] = {2, 2, 2, 2, 2};  // far beyond any joint at a full fist
      m.map.bias[j] = 0;
    }
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  core::Estimator est(res.model);
  core::Output out;
  est.step({4095, 4095, 4095, 4095, 4095}, out);
  for (int j = 0; j < model::kJoints; ++j) EXPECT_EQ(out.angle[j].raw, 100 << 16);
  EXPECT_TRUE(out.flags & core::kFlagRangeClamped);
  est.step({0, 0, 0, 0, 0}, out);
  for (int j = 0; j < model::kJoints; ++j) EXPECT_EQ(out.angle[j].raw, -10 * 65536);
}

TEST(Estimator, ResetStartsAFreshRecording) {
  auto spec = test_models::curved_model(3, 16, 2);
  spec.method = model::Method::natural;
  for (auto& m : spec.motions)
    for (int j = 0; j < model::kJoints; ++j) m.map.w[j] = {0.3, 0.2, 0.1, 0.2, 0.3};
  spec.mix = {15.0, 0.98};
  spec.smooth = {true, 75.0, 1.0, 0.2, 1.0};
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  core::Estimator est(res.model);
  core::Output first, again, later;
  est.step({1000, 2000, 1500, 900, 3000}, first);
  for (int k = 0; k < 20; ++k) est.step({3000, 100, 2500, 3900, 200}, later);
  est.reset();
  est.step({1000, 2000, 1500, 900, 3000}, again);
  EXPECT_EQ(first.angle, again.angle);
  EXPECT_EQ(first.ratio, again.ratio);
  EXPECT_NE(first.angle, later.angle);
}
