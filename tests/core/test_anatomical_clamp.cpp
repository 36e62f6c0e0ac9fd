// The anatomical clamp (core/anatomical_clamp.hpp): every joint held inside
// the model's range and the hold reported, alone and at the end of the joint
// maps.
#include <gtest/gtest.h>

#include "glovebridge/core/anatomical_clamp.hpp"
#include "glovebridge/core/estimator.hpp"
#include "natural_test.hpp"

namespace glovebridge::core {

using namespace natural_test;

TEST(AnatomicalClamp, HoldsAJointInsideItsRangeAndSaysSo) {
  Model m{};
  m.angle_min.fill(Q16::from_int(-10));
  m.angle_max.fill(Q16::from_int(100));
  m.angle_max[4] = Q16::from_int(45);
  Q16 a = Q16::from_int(50);
  EXPECT_FALSE(clamp_anatomically(m, 0, a));
  EXPECT_EQ(a, Q16::from_int(50));
  EXPECT_TRUE(clamp_anatomically(m, 4, a));  // joint 4's own range
  EXPECT_EQ(a, Q16::from_int(45));
  a = Q16::from_raw(-10 * 65536 - 1);
  EXPECT_TRUE(clamp_anatomically(m, 0, a));
  EXPECT_EQ(a, Q16::from_int(-10));
  a = Q16::from_int(100);  // the range's ends are inside it
  EXPECT_FALSE(clamp_anatomically(m, 0, a));
}

TEST(AnatomicalClamp, TheJointMapsHoldEveryJointAndFlagIt) {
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

}  // namespace glovebridge::core
