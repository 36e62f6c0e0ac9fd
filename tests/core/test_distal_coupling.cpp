// Eq. 3 in the core (core/distal_coupling.cpp): the distal joint follows the
// middle one, DIP = ratio * PIP + offset per finger, saturating; and through
// the whole estimator of a paper-method model.
#include <gtest/gtest.h>

#include <cmath>

#include "glovebridge/core/distal_coupling.hpp"
#include "glovebridge/core/estimator.hpp"
#include "glovebridge/model/compile.hpp"
#include "test_models.hpp"

namespace glovebridge::core {
namespace {

Q16 deg_q16(double v) { return Q16::from_raw(static_cast<std::int32_t>(std::lround(v * 65536))); }

TEST(DistalCoupling, SetsTheDistalJointFromTheMiddleOneAlone) {
  Model m{};
  for (int f = 0; f < kFingers; ++f) {
    m.dip_ratio[f] = deg_q16(0.5 + 0.1 * f);
    m.dip_offset[f] = deg_q16(f - 2.0);
  }
  Angles a{};
  for (int f = 0; f < kFingers; ++f) {
    a[f * kSlots + 0] = deg_q16(11.0 * f);  // the MCP: untouched
    a[f * kSlots + 1] = deg_q16(40.0 + f);
    a[f * kSlots + 2] = deg_q16(999);  // replaced
  }
  const Angles before = a;
  couple_distal(m, a);
  for (int f = 0; f < kFingers; ++f) {
    EXPECT_EQ(a[f * kSlots + 0], before[f * kSlots + 0]);
    EXPECT_EQ(a[f * kSlots + 1], before[f * kSlots + 1]);
    // From the Q16 ratio and offset the model holds, rounded once to Q16.
    const double want =
        to_double(m.dip_ratio[f]) * to_double(before[f * kSlots + 1]) + to_double(m.dip_offset[f]);
    EXPECT_NEAR(to_double(a[f * kSlots + 2]), want, 1.0 / 65536) << "finger " << f;
  }
}

TEST(DistalCoupling, SaturatesInsteadOfWrapping) {
  Model m{};
  m.dip_ratio.fill(Q16::from_int(1));
  m.dip_offset.fill(Q16::from_raw(kRawMax));
  Angles a{};
  for (int f = 0; f < kFingers; ++f) a[f * kSlots + 1] = Q16::from_int(30000);
  couple_distal(m, a);
  for (int f = 0; f < kFingers; ++f) EXPECT_EQ(a[f * kSlots + 2].raw, kRawMax);
}

TEST(DistalCoupling, TheEstimatorFollowsEquation3) {
  model::ModelSpec spec = test_models::curved_model(2, 8, 2);
  spec.dip.ratio.fill(2.0 / 3);
  spec.dip.offset.fill(0.0);
  const auto res = model::compile(spec);
  Estimator est(res.model);
  Output out;
  est.step({1000, 2000, 3000, 500, 2500}, out);
  for (int f = 0; f < 5; ++f)
    EXPECT_NEAR(to_double(out.angle[f * 3 + 2]), to_double(out.angle[f * 3 + 1]) * 2 / 3, 1e-3);
}

}  // namespace
}  // namespace glovebridge::core
