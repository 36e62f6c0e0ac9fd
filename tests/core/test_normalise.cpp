// Eq. 4 in the core (core/normalise.cpp): S = gain * counts + offset in Q16,
// the count held at kMaxCount and S at the sensor limit, each flagged; and
// against eq. 4 in double (model::eq4_sensor) over the whole count range.
#include <gtest/gtest.h>

#include <cmath>

#include "glovebridge/core/normalise.hpp"
#include "glovebridge/model/eq4.hpp"

namespace glovebridge::core {
namespace {

Calibration calibration(double gain, double offset) {
  Calibration c;
  for (int f = 0; f < kFingers; ++f) {
    c.gain[f] = Q24::from_raw(static_cast<std::int32_t>(std::lround(gain * (1 << 24))));
    c.offset[f] = Q16::from_raw(static_cast<std::int32_t>(std::lround(offset * 65536)));
  }
  return c;
}

TEST(Normalise, IsEquation4RoundedToQ16) {
  const Calibration cal = calibration(0.05, -20);
  Sensors s{};
  EXPECT_FALSE(normalise(cal, {0, 1000, 2000, 3000, 4095}, s));
  const double counts[] = {0, 1000, 2000, 3000, 4095};
  for (int f = 0; f < kFingers; ++f) {
    const double want = to_double(cal.gain[f]) * counts[f] + to_double(cal.offset[f]);
    EXPECT_NEAR(to_double(s[f]), want, 1.0 / 65536) << "finger " << f;
  }
}

TEST(Normalise, ACountAbove12BitsIsHeldAndFlagged) {
  const Calibration cal = calibration(0.05, 0);
  Sensors held{}, at_max{};
  EXPECT_TRUE(normalise(cal, {5000, 4096, 65535, 4095, 0}, held));
  EXPECT_FALSE(normalise(cal, {4095, 4095, 4095, 4095, 0}, at_max));
  EXPECT_EQ(held, at_max);
}

TEST(Normalise, SIsHeldAtTheSensorLimitAndFlagged) {
  // 1 degree per count: 4095 counts lie far beyond +-512 degrees.
  Sensors s{};
  EXPECT_TRUE(normalise(calibration(1.0, 0), {4095, 600, 512, 0, 0}, s));
  EXPECT_EQ(s[0].raw, kSensorLimitDeg << 16);
  EXPECT_EQ(s[1].raw, kSensorLimitDeg << 16);
  EXPECT_EQ(s[2].raw, kSensorLimitDeg << 16);  // exactly at the limit: kept
  EXPECT_TRUE(normalise(calibration(-1.0, 0), {4095, 0, 0, 0, 0}, s));
  EXPECT_EQ(s[0].raw, -(kSensorLimitDeg << 16));
  EXPECT_FALSE(normalise(calibration(1.0, 0), {512, 511, 0, 0, 0}, s));
}

TEST(Normalise, AgreesWithEquation4InDoubleOverEveryCount) {
  const Calibration cal = calibration(0.0713, -31.5);
  model::Calibration spec;
  spec.gain.fill(to_double(cal.gain[0]));
  spec.offset.fill(to_double(cal.offset[0]));
  for (int c = 0; c <= kMaxCount; ++c) {
    Sensors s{};
    const auto u = static_cast<std::uint16_t>(c);
    normalise(cal, {u, u, u, u, u}, s);
    EXPECT_NEAR(to_double(s[0]), model::eq4_sensor(spec, 0, c), 1.0 / 65536) << "count " << c;
  }
}

}  // namespace
}  // namespace glovebridge::core
