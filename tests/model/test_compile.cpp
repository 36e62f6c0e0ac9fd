#include <gtest/gtest.h>

#include <cmath>

#include "glovebridge/core/int_math.hpp"
#include "glovebridge/model/compile.hpp"
#include "test_models.hpp"

namespace glovebridge::model {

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

TEST(Compile, OpenHandResetFromTheTrajectories) {
  auto spec = test_models::natural_variant(test_models::curved_model(2, 8, 1), 1);
  spec.motions[0].trajectory.front() = {0, 0, 0, 0, 0};
  spec.motions[0].trajectory.back() = {35, 40, 0, 0, 0};
  spec.motions[1].trajectory.front() = {10, 0, 0, 0, 0};
  spec.motions[1].trajectory.back() = {5, 0, 0, 0, 120};
  // Open hand (5, 0, 0, 0, 0); extent the mean of 50 and 120.
  const auto open = model::open_hand(spec.motions);
  EXPECT_DOUBLE_EQ(open.pose[0], 5);
  EXPECT_DOUBLE_EQ(open.extent, 85);
  auto res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  EXPECT_EQ(res.model.mix.reset_d2, 0);  // no reset asked for
  spec.mix.reset = 0.2;
  res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  EXPECT_EQ(res.model.mix.open[0].raw, 5 << 16);
  EXPECT_EQ(res.model.mix.open[4].raw, 0);
  EXPECT_NEAR(std::ldexp(static_cast<double>(res.model.mix.reset_d2), -32), 17.0 * 17.0, 1e-6);
}

TEST(Compile, SegmentsArePrecomputedFromThePoints) {
  const auto spec = test_models::curved_model(1, 5, 1);
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  const auto& m = res.model.motion[0];
  EXPECT_EQ(m.narrow, 1);  // every point inside the sensor limit
  for (int k = 0; k < 4; ++k) {
    double len2 = 0;
    for (int f = 0; f < 5; ++f) {
      len2 += std::pow(core::to_double(m.point[k + 1][f]) - core::to_double(m.point[k][f]), 2);
    }
    EXPECT_NEAR(m.segment_length[k] / 65536.0, std::sqrt(len2), 2e-5);
    // The reciprocal the 32-bit targets divide by (core/int_math.hpp).
    EXPECT_EQ(m.segment_inverse[k],
              core::reciprocal32(static_cast<std::uint32_t>(m.segment_length[k])));
  }
  EXPECT_EQ(m.segment_length[4], 0);
}

}  // namespace glovebridge::model
