#include <gtest/gtest.h>

#include "glovebridge/core/baseline.hpp"
#include "glovebridge/core/estimator.hpp"
#include "glovebridge/core/joint_curves.hpp"
#include "glovebridge/model/compile.hpp"
#include "glovebridge/reference/reference_estimator.hpp"
#include "test_models.hpp"

namespace glovebridge::core {

namespace {
double deg(core::Q16 q) { return core::to_double(q); }
}  // namespace

// Eq. 8 is linear: blending coefficients then evaluating equals blending the
// evaluated angles. Checked in the reference and in the core.
TEST(JointCurves, BlendingCoefficientsEqualsBlendingAngles) {
  auto spec = test_models::curved_model(3, 32, 21);
  spec.clamp_cubics = false;
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> s(-30, 250), r(0, 1);
  for (int i = 0; i < 3000; ++i) {
    reference::Sensors S{};
    for (auto& v : S) v = s(rng);
    std::array<double, reference::kMaxMotions> ratio{};
    double sum = 0;
    for (int p = 0; p < 3; ++p) sum += (ratio[p] = r(rng));
    for (int p = 0; p < 3; ++p) ratio[p] /= sum;
    const auto a = reference::blend_coefficients(spec, ratio, S);
    const auto b = reference::blend_angles(spec, ratio, S);
    for (int j = 0; j < model::kJoints; ++j) ASSERT_NEAR(a[j], b[j], 1e-9);

    core::Sensors cs{};
    core::Ratios cr{};
    for (int f = 0; f < 5; ++f) cs[f] = core::Q16::from_raw(int(std::lround(S[f] * 65536)));
    int total = 0;
    for (int p = 0; p < 2; ++p) total += (cr[p] = core::Q16::from_raw(int(ratio[p] * 65536))).raw;
    cr[2] = core::Q16::from_raw(65536 - total);
    core::Angles ca{}, cb{};
    core::blend_coefficients(res.model, cr, cs, ca);
    core::blend_angles(res.model, cr, cs, cb);
    for (int j = 0; j < model::kJoints; ++j) ASSERT_NEAR(deg(ca[j]), deg(cb[j]), 0.002);
  }
}

TEST(JointCurves, ClampHoldsEachCubicInsideItsFittedRange) {
  auto spec = test_models::curved_model(1, 16, 4);
  spec.clamp_cubics = true;
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  const auto& c = spec.motions[0].cubic[2][0];  // middle finger, joint 3
  core::Ratios r{};
  r[0] = core::Q16::from_int(1);
  core::Sensors s{};
  s.fill(core::Q16::from_int(400));  // far beyond every s_max
  core::Angles out{};
  EXPECT_TRUE(core::blend_angles(res.model, r, s, out));
  const double at_max = ((c.c[3] * c.s_max + c.c[2]) * c.s_max + c.c[1]) * c.s_max + c.c[0];
  EXPECT_NEAR(deg(out[2 * 3 + 0]), at_max, 0.01);
}

TEST(JointCurves, BaselineFollowsEquations1To3) {
  model::ModelSpec spec = test_models::curved_model(1, 4, 8);
  spec.method = model::Method::baseline;
  const auto res = model::compile(spec);
  core::Estimator est(res.model);
  core::Output out;
  const core::Counts counts{100, 1200, 2400, 3600, 4095};
  est.step(counts, out);
  EXPECT_EQ(out.motion_count, 0);
  const auto ref = reference::estimate(spec, counts);
  for (int f = 0; f < 5; ++f) {
    const double j3 = spec.baseline.a[f] * ref.s[f] + spec.baseline.b[f];
    const double j1 = spec.baseline.c[f] * j3 + spec.baseline.d[f];
    EXPECT_NEAR(deg(out.angle[f * 3 + 0]), j3, 0.01);
    EXPECT_NEAR(deg(out.angle[f * 3 + 2]), j1, 0.01);
    EXPECT_NEAR(deg(out.angle[f * 3 + 1]), j1 * 1.5, 0.01);  // j1 = (2/3) j2
  }
}

TEST(JointCurves, OutOfRangeCountsAreClampedAndFlagged) {
  const auto spec = test_models::curved_model(2, 8, 3);
  const auto res = model::compile(spec);
  core::Estimator est(res.model);
  core::Output a, b;
  est.step({65535, 4095, 0, 0, 0}, a);
  est.step({4095, 4095, 0, 0, 0}, b);
  EXPECT_TRUE(a.flags & core::kFlagInputClamped);
  EXPECT_FALSE(b.flags & core::kFlagInputClamped);
  EXPECT_EQ(a.angle, b.angle);
}

}  // namespace glovebridge::core
