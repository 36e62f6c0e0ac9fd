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
    core::filter_mix(p, distances({5, 30, 40}), 3, st, r);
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
    core::filter_mix(p, distances({3, 12}), 2, st, r);
    st.primed = true;
  }
  core::filter_mix(p, distances({12, 3}), 2, st, r);
  EXPECT_GT(r[0].raw, r[1].raw) << "one odd frame flipped the motion";
  int frames = 1;
  while (r[1].raw <= r[0].raw && frames < 100) {
    core::filter_mix(p, distances({12, 3}), 2, st, r);
    ++frames;
  }
  EXPECT_LE(frames, 10);
  EXPECT_GE(frames, 2);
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
    const double raw = s[1].raw / 65536.0;
    core::smooth_sensors(p, st, s);
    st.primed = true;
    const double out = s[1].raw / 65536.0;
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
    out = s[1].raw / 65536.0;
    ++frames;
    if (out >= 100 + 0.9 * 60) break;
  }
  EXPECT_LE(frames, 3) << "reached " << out;
}

TEST(JointMap, RangesHoldEveryJointAndFlagIt) {
  auto spec = test_models::curved_model(2, 8, 1);
  spec.method = model::Method::natural;
  for (auto& m : spec.motions)
    for (int j = 0; j < model::kJoints; ++j) {
      m.map.w[j] = {2, 2, 2, 2, 2};  // far beyond any joint at a full fist
      m.map.bias[j] = 0;
    }
  for (int j = 0; j < model::kJoints; ++j) {
    spec.angle_min[j] = -10;
    spec.angle_max[j] = 100;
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
