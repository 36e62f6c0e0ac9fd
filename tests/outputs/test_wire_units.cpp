// wire::round_half_away, the rounding of every HID and CAN value: exactly
// std::lround (half away from zero) on every float the encoders can give it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "glovebridge/hal/outputs/wire_units.hpp"

namespace glovebridge::hal::outputs::wire {

TEST(WireUnits, RoundsAsLroundOnEveryKindOfFloat) {
  long compared = 0;
  // Every half step and its two neighbours over the encoders' ranges (and more:
  // centidegrees reach +-18000, HID ratios 10000, curls 65535).
  for (int k = -(1 << 18); k <= (1 << 18); ++k) {
    const float half = static_cast<float>(k) / 2.0f;
    for (float v : {half, std::nextafter(half, 1e30f), std::nextafter(half, -1e30f)}) {
      ASSERT_EQ(round_half_away(v), std::lround(v)) << std::hexfloat << v;
      ++compared;
    }
  }
  // Random magnitudes from 2^-30 to 2^26 (past 2^23, where every float is an integer).
  std::mt19937 rng(20261223);
  std::uniform_real_distribution<float> exponent(-30.0f, 26.0f);
  std::bernoulli_distribution negative(0.5);
  for (int i = 0; i < 2'000'000; ++i) {
    const float v = std::exp2(exponent(rng)) * (negative(rng) ? -1.0f : 1.0f);
    ASSERT_EQ(round_half_away(v), std::lround(v)) << std::hexfloat << v;
    ++compared;
  }
  EXPECT_EQ(round_half_away(-0.0f), 0);
  EXPECT_EQ(round_half_away(-2.5f), -3);
  EXPECT_EQ(round_half_away(2.5f), 3);
  EXPECT_EQ(round_half_away(0.49999997f), 0);  // the float just below a half
  EXPECT_GT(compared, 3'500'000);
}

}  // namespace glovebridge::hal::outputs::wire
