#include <gtest/gtest.h>

#include <cmath>

#include "glovebridge/model/compile.hpp"
#include "test_models.hpp"

using namespace glovebridge;

TEST(Compile, RefusesValuesOutsideTheFixedPointFormats) {
  auto spec = test_models::curved_model(2, 4, 1);
  spec.calibration.gain[1] = 300.0;        // Q8.24 holds +-128 degrees per count
  spec.motions[0].cubic[0][0].c[3] = 1.0;  // 1 * 256^3 exceeds the Q12 coefficient range
  spec.motions[1].trajectory[2][4] = NAN;
  const auto res = model::compile(spec);
  ASSERT_EQ(res.errors.size(), 3u);
  EXPECT_NE(res.errors[0].find("calibration gain index"), std::string::npos) << res.errors[0];
  EXPECT_NE(res.errors[1].find("c3"), std::string::npos) << res.errors[1];
  EXPECT_NE(res.errors[2].find("not a finite number"), std::string::npos) << res.errors[2];
}

TEST(Compile, RefusesMoreThanTheCoreHolds) {
  auto spec = test_models::curved_model(9, 4, 1);
  EXPECT_FALSE(model::compile(spec).ok());
  spec = test_models::curved_model(2, 65, 1);
  EXPECT_FALSE(model::compile(spec).ok());
}

TEST(Compile, SegmentsArePrecomputedFromThePoints) {
  const auto spec = test_models::curved_model(1, 5, 1);
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  const auto& m = res.model.motion[0];
  for (int k = 0; k < 4; ++k) {
    double len2 = 0;
    for (int f = 0; f < 5; ++f) {
      EXPECT_EQ(m.segment[k][f], m.point[k + 1][f].raw - m.point[k][f].raw);
      len2 += std::pow((m.point[k + 1][f].raw - m.point[k][f].raw) / 65536.0, 2);
    }
    EXPECT_NEAR(m.segment_length[k] / 65536.0, std::sqrt(len2), 2e-5);
  }
  EXPECT_EQ(m.segment_length[4], 0);
}
