// eq4.hpp replaced five spellings of METHOD.md eq. 4: the reference
// estimator's normalise (clamped S), user_motions' sensors_from_counts (S not
// clamped: wrong, the core saturates it), and three inverses (the simulated
// glove's counts_from_sensors, gesture_config's counts_for without a zero-gain
// guard, and the MCU test cases' truncation of v + 0.5). The old formulas are
// written out here, so the callers' results are checked, not assumed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "glovebridge/core/capacity.hpp"
#include "glovebridge/core/model.hpp"
#include "glovebridge/model/eq4.hpp"

namespace glovebridge::model {
namespace {

Calibration random_calibration(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> gain(-0.6, 0.6), offset(-300.0, 300.0);
  Calibration cal;
  for (int f = 0; f < kFingers; ++f) {
    cal.gain[f] = gain(rng);
    cal.offset[f] = offset(rng);
  }
  return cal;
}

TEST(Eq4, SensorIsTheReferencesClampedLineAndTheCoresHeldCount) {
  std::mt19937_64 rng(4);
  std::uniform_int_distribution<int> count(0, 65535);
  for (int i = 0; i < 20000; ++i) {
    const Calibration cal = random_calibration(rng);
    const int f = i % kFingers;
    const auto c = static_cast<std::uint16_t>(count(rng));
    const double line = cal.gain[f] * std::min<double>(c, 4095) + cal.offset[f];
    const double reference = std::clamp(line, -512.0, 512.0);  // reference_estimator.cpp
    ASSERT_EQ(eq4_sensor(cal, f, c), reference) << c;
    if (std::fabs(line) <= 512) {
      ASSERT_EQ(eq4_sensor(cal, f, c), line) << "user_motions' unclamped form, inside the limit";
    }
  }
  Calibration big;
  big.gain = {1, 1, 1, 1, 1};
  big.offset = {0, 0, 0, 0, -1000};
  EXPECT_EQ(eq4_sensor(big, 0, 4095), core::kSensorLimitDeg);  // user_motions said 4095
  EXPECT_EQ(eq4_sensor(big, 4, 0), -core::kSensorLimitDeg);    // and -1000
}

TEST(Eq4, CountIsTheInverseTheThreeCallersComputed) {
  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> s(-700.0, 700.0);
  for (int i = 0; i < 200000; ++i) {
    const Calibration cal = random_calibration(rng);
    const int f = i % kFingers;
    const double v = s(rng);
    const double raw = (v - cal.offset[f]) / cal.gain[f];
    const auto sim = static_cast<std::uint16_t>(std::clamp(std::round(raw), 0.0, 4095.0));
    const auto gesture =
        static_cast<std::uint16_t>(std::lround(std::clamp(raw, 0.0, double(core::kMaxCount))));
    const double held = raw < 0 ? 0 : (raw > 4095 ? 4095 : raw);
    const auto mcu = static_cast<std::uint16_t>(held + 0.5);
    const std::uint16_t one = eq4_count(cal, f, v);
    ASSERT_EQ(one, sim) << v;
    ASSERT_EQ(one, gesture) << v;
    ASSERT_EQ(one, mcu) << v;
  }
}

TEST(Eq4, CountOfAFingerWithoutGainIsZero) {
  Calibration none;  // gesture_config divided by this zero gain
  none.offset = {1, 2, 3, 4, 5};
  for (int f = 0; f < kFingers; ++f) {
    EXPECT_EQ(eq4_count(none, f, 100.0), 0);
    EXPECT_EQ(eq4_count(none, f, none.offset[f]), 0);  // 0 / 0
  }
  Calibration one;
  one.gain = {0.5, 0.5, 0.5, 0.5, 0.5};
  EXPECT_EQ(eq4_count(one, 0, std::nan("")), 0);
  EXPECT_EQ(eq4_count(one, 0, 1e300), core::kMaxCount);
  EXPECT_EQ(eq4_count(one, 0, -1e300), 0);
  EXPECT_EQ(eq4_count(one, 0, 100.25), 201);  // 200.5 rounds away from zero
}

}  // namespace
}  // namespace glovebridge::model
