// The natural method as a whole in the fixed-point core, and e^-x. Its steps
// have their own files: test_smoothing, test_mix_filter, test_joint_map,
// test_anatomical_clamp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/core/exp_fixed.hpp"
#include "glovebridge/core/natural.hpp"
#include "glovebridge/model/compile.hpp"
#include "natural_test.hpp"
#include "test_models.hpp"

namespace glovebridge::core {

using namespace natural_test;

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

}  // namespace glovebridge::core
