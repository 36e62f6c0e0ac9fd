#include <gtest/gtest.h>

#include "glovebridge/fitting/resample.hpp"

namespace glovebridge::fitting {
namespace {

TrialData ramp(const std::vector<double>& t) {
  TrialData d;
  d.origin = "ramp.csv:2";
  d.t = t;
  for (double x : t) {
    Joints j{};
    for (int k = 0; k < model::kJoints; ++k) j[k] = 10.0 * x + k;  // linear in time
    d.joints.push_back(j);
  }
  return d;
}

TEST(ResampleUniform, InterpolatesIrregularRowsAtTheRate) {
  const TrialData d = ramp({1.0, 1.013, 1.05, 1.051, 1.2, 1.31});
  const TrialData r = resample_uniform(d, 100);
  ASSERT_EQ(r.t.size(), 32u);  // 1.00 .. 1.31 every 10 ms
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    EXPECT_NEAR(r.t[i], 1.0 + 0.01 * i, 1e-12);
    EXPECT_NEAR(r.joints[i][0], 10.0 * r.t[i], 1e-9);
    EXPECT_NEAR(r.joints[i][14], 10.0 * r.t[i] + 14, 1e-9);
  }
}

TEST(ResampleUniform, HeldValuesAndZeroRate) {
  // A repeated timestamp (the glove's held values) must not divide by zero.
  const TrialData d = ramp({0, 0.1, 0.1, 0.2});
  const TrialData r = resample_uniform(d, 50);
  ASSERT_EQ(r.t.size(), 11u);
  EXPECT_NEAR(r.joints[5][0], 1.0, 1e-9);
  EXPECT_EQ(resample_uniform(d, 0).t.size(), 4u);
}

TEST(ResampleUniform, TimeGoingBackwardsNamesTheTrial) {
  const TrialData d = ramp({0, 0.2, 0.1});
  try {
    resample_uniform(d, 100);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ramp.csv:2"), std::string::npos) << e.what();
  }
}

TEST(ResampleNormalised, EndpointsAndMiddle) {
  const TrialData d = ramp({2.0, 2.5, 3.0, 6.0});
  const auto r = resample_normalised(d, 5);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_NEAR(r[0][0], 20, 1e-9);
  EXPECT_NEAR(r[2][0], 40, 1e-9);  // u = 0.5 -> t = 4
  EXPECT_NEAR(r[4][0], 60, 1e-9);
  // Zero duration: by row index.
  TrialData still = ramp({1, 1, 1});
  still.joints[2][0] = 30;
  const auto s = resample_normalised(still, 3);
  EXPECT_NEAR(s[1][0], 10, 1e-9);
  EXPECT_NEAR(s[2][0], 30, 1e-9);
  EXPECT_THROW(resample_normalised(d, 1), std::invalid_argument);
}

}  // namespace
}  // namespace glovebridge::fitting
