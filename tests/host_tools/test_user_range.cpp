#include <gtest/gtest.h>

#include <cmath>

#include "glovebridge/evaluation/metrics.hpp"
#include "glovebridge/evaluation/user_range.hpp"

namespace glovebridge::evaluation {
namespace {

SensorSpan span(double low, double high) {
  SensorSpan s;
  s.low.fill(low);
  s.high.fill(high);
  return s;
}

TEST(UserRange, OffsetOnlyMovesTheOpenHandOntoThePopulations) {
  const SensorCorrection c = correction(span(10, 110), span(0, 200), false);
  for (std::size_t f = 0; f < c.gain.size(); ++f) {
    EXPECT_DOUBLE_EQ(c.gain[f], 1.0);
    EXPECT_DOUBLE_EQ(c.offset[f], -10.0);
  }
}

TEST(UserRange, GainMatchesTheSpanWithinItsLimits) {
  const SensorCorrection c = correction(span(10, 110), span(0, 200), true);
  EXPECT_DOUBLE_EQ(c.gain[0], 2.0);
  EXPECT_DOUBLE_EQ(c.offset[0], -20.0);  // 2 * 10 - 20 = 0: the low end lands on 0
  // A span of 300 onto 1 would be a gain of 1/300: held at 0.5.
  EXPECT_DOUBLE_EQ(correction(span(0, 300), span(0, 1), true).gain[1], 0.5);
  // Under 5 degrees of movement no gain is measured, only the offset.
  const SensorCorrection still = correction(span(20, 23), span(0, 200), true);
  EXPECT_DOUBLE_EQ(still.gain[2], 1.0);
  EXPECT_DOUBLE_EQ(still.offset[2], -20.0);
}

TEST(UserRange, PersonIsTheSubjectElseTheSuTokenElseTheFile) {
  fitting::TrialData t;
  t.subject = "S3";
  t.origin = "data/S3_ziptie.csv:2";
  EXPECT_EQ(person_of(t), "S3");
  t.subject.clear();
  t.origin = "data/02_i_r_ex02-rad-021-grasp-su01.csv:2";
  EXPECT_EQ(person_of(t), "su01");
  t.origin = "data/anonymous.csv:7";
  EXPECT_EQ(person_of(t), "data/anonymous.csv");
}

TEST(UserRange, SpanIsOverTheFirstSecondsOnly) {
  fitting::TrialData t;
  // Fingers' S = MCP + PIP rise 10 degrees a second for 10 s (MCP = PIP).
  for (int k = 0; k <= 100; ++k) {
    t.t.push_back(0.1 * k);
    fitting::Joints j{};
    for (std::size_t i = 3; i < j.size(); ++i) j[i] = 0.5 * k * 0.1 * 10.0 * ((i % 3) != 2);
    t.joints.push_back(j);
  }
  const SensorSpan s = span_of(t, 2.0, 10.0);  // S from 0 to 20 degrees
  EXPECT_NEAR(s.low[1], 1.0, 1e-9);            // 5th percentile of 0..20 in 21 steps
  EXPECT_NEAR(s.high[1], 19.0, 1e-9);
}

TEST(Metrics, FourteenJointsLeaveOutThumbCmcOnly) {
  Metrics m;
  fitting::Joints truth{}, est{};
  est[0] = 10;  // thumb_cmc
  m.add_frame(truth, est, "");
  EXPECT_DOUBLE_EQ(m.without_cmc.rms(), 0.0);
  EXPECT_EQ(m.without_cmc.n, 14);
  est[4] = 14;  // index_pip
  m.add_frame(truth, est, "");
  EXPECT_NEAR(m.without_cmc.rms(), std::sqrt(14.0 * 14.0 / 28.0), 1e-12);
}

}  // namespace
}  // namespace glovebridge::evaluation
