#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "glovebridge/core/fixed.hpp"
#include "glovebridge/core/int_math.hpp"

namespace glovebridge::core {

TEST(Fixed, SaturatesInsteadOfWrapping) {
  const Q16 big = Q16::from_raw(kRawMax - 5);
  EXPECT_EQ(sat_add(big, Q16::from_int(1)).raw, kRawMax);
  EXPECT_EQ(sat_sub(Q16::from_raw(kRawMin + 5), Q16::from_int(1)).raw, kRawMin);
  EXPECT_EQ(Q16::from_int(40000).raw, kRawMax);  // beyond +-32768 degrees
  EXPECT_EQ(mul<16>(Q16::from_int(30000), Q16::from_int(30000)).raw, kRawMax);
  EXPECT_EQ(mul<16>(Q16::from_int(-30000), Q16::from_int(30000)).raw, kRawMin);
  EXPECT_EQ((convert<24>(Q16::from_int(200))).raw, kRawMax);  // Q24 holds +-128 only
}

TEST(Fixed, MultiplyRoundsToNearest) {
  // 1.5 * 2.25 = 3.375 exactly.
  EXPECT_EQ(mul<16>(Q16::from_raw(3 << 15), Q16::from_raw(9 << 14)).raw, 27 << 13);
  // Ties go toward +infinity: 0.5 LSB -> 1, -0.5 LSB -> 0, -1.5 LSB -> -1.
  EXPECT_EQ(mul<16>(Q16::from_raw(1), Q16::from_raw(1 << 15)).raw, 1);
  EXPECT_EQ(mul<16>(Q16::from_raw(-1), Q16::from_raw(1 << 15)).raw, 0);
  EXPECT_EQ(convert<12>(Q16::from_raw(-24)).raw, -1);
  EXPECT_EQ(convert<12>(Q16::from_raw(-25)).raw, -2);  // -1.5625 -> -2
}

TEST(Fixed, MultiplyMatchesRealArithmetic) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::int32_t> any(-(1 << 26), 1 << 26);
  for (int i = 0; i < 20000; ++i) {
    const Q16 a = Q16::from_raw(any(rng)), b = Q16::from_raw(any(rng) >> 6);
    const double exact = std::ldexp(double(a.raw) * double(b.raw), -32);
    const double got = std::ldexp(double(mul<16>(a, b).raw), -16);
    if (std::fabs(exact) < 32000) {
      ASSERT_NEAR(got, exact, std::ldexp(1.0, -17) + 1e-12);
    }
  }
}

// from_double replaced three conversions: compile.cpp's round(ldexp(v, F))
// with its "does not fit" refusal, and the gesture and pose paths'
// lround(v * 65536.0). Every value those callers could convert gets the same
// raw value; what does not fit is refused, never clipped.
TEST(Fixed, FromDoubleMatchesTheConversionsItReplaced) {
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<double> wide(-40000.0, 40000.0);
  std::uniform_int_distribution<std::int64_t> raw(INT32_MIN, INT32_MAX);
  const auto old_compile = [](double v, int frac, std::int64_t& out) {
    const double scaled = std::round(std::ldexp(v, frac));
    if (scaled > 2147483647.0 || scaled < -2147483648.0) return false;
    out = static_cast<std::int64_t>(scaled);
    return true;
  };
  std::vector<double> vs = {0.0,
                            -0.0,
                            0.5 / 65536,
                            -0.5 / 65536,
                            1.5 / 65536,
                            -1.5 / 65536,
                            0.49999999999999994 / 65536,
                            32767.99999,
                            -32768.0,
                            32768.0,
                            -32768.00000762939,
                            30000.0,
                            -30000.0};
  for (int i = 0; i < 200000; ++i) vs.push_back(wide(rng));
  // Exact halves and their neighbours, where rounding rules differ.
  for (int i = 0; i < 20000; ++i) {
    const double h = (static_cast<double>(raw(rng)) + 0.5) / 65536.0;
    vs.insert(vs.end(), {h, std::nextafter(h, 0.0), std::nextafter(h, 1e9)});
  }
  for (const double v : vs) {
    Q16 q = Q16::from_raw(12345);
    std::int64_t want = 0;
    const bool fits = old_compile(v, 16, want);
    ASSERT_EQ(from_double(v, q), fits) << v;
    if (fits) {
      ASSERT_EQ(q.raw, want) << v;
      if (std::fabs(v) <= 30000) {
        ASSERT_EQ(q.raw, std::lround(v * 65536.0)) << v;
      }
    } else {
      ASSERT_EQ(q.raw, 12345) << "a refusal leaves the value untouched: " << v;
    }
  }
  for (const double v :
       {1.0, -2.0, 1.9999999990686774, 2.0 - 0.5 / (1 << 30), -2.0000000004656613}) {
    Fixed<30> f;
    std::int64_t want = 0;
    const bool fits = old_compile(v, 30, want);
    ASSERT_EQ(from_double(v, f), fits) << v;
    if (fits) {
      EXPECT_EQ(f.raw, want) << v;
    }
  }
  Q16 q;
  EXPECT_FALSE(from_double(std::nan(""), q));
  EXPECT_FALSE(from_double(INFINITY, q));
  EXPECT_FALSE(from_double(-INFINITY, q));
  EXPECT_FALSE(from_double(1e308, q));
  static_assert([] {
    Q16 c;
    return from_double(1.5, c) && c.raw == 3 << 15;
  }());  // constexpr: usable where the core's constants are built
}

TEST(IntMath, IsqrtIsTheFloorRootEverywhere) {
  const std::uint64_t edges[] = {0,
                                 1,
                                 2,
                                 3,
                                 4,
                                 15,
                                 16,
                                 17,
                                 0xFFFFFFFFull,
                                 0x100000000ull,
                                 0xFFFFFFFE00000001ull,
                                 0xFFFFFFFFFFFFFFFFull};
  for (std::uint64_t v : edges) {
    const std::uint64_t r = isqrt64(v);
    EXPECT_LE(r * r, v) << v;
    if (r < 0xFFFFFFFFull) {
      EXPECT_GT((r + 1) * (r + 1), v) << v;
    }
  }
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t v = rng() >> (rng() % 64);
    const std::uint64_t r = isqrt64(v);
    ASSERT_LE(r * r, v) << v;
    if (r < 0xFFFFFFFFull) {
      ASSERT_GT((r + 1) * (r + 1), v) << v;
    }
  }
}

TEST(IntMath, BitLength) {
  EXPECT_EQ(bit_length(0), 0);
  EXPECT_EQ(bit_length(1), 1);
  EXPECT_EQ(bit_length(255), 8);
  EXPECT_EQ(bit_length(~0ull), 64);
}

}  // namespace glovebridge::core
