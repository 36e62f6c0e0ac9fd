// hal::append_fixed, the one number formatter of every line format: what
// printf's "%*.*f" writes, and 0 for what JSON and CSV cannot hold.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "glovebridge/hal/number_text.hpp"

namespace glovebridge::hal {

namespace {

std::string fixed(double v, int decimals, int width = 0) {
  std::string s = "x";  // appends, never replaces
  append_fixed(s, v, decimals, width);
  return s;
}

}  // namespace

TEST(NumberText, DecimalsRoundAsPrintfDoes) {
  EXPECT_EQ(fixed(12.345678, 2), "x12.35");
  EXPECT_EQ(fixed(-0.00004, 4), "x-0.0000");
  EXPECT_EQ(fixed(0.5, 0), "x0");  // round half to even, as printf
  EXPECT_EQ(fixed(1.0 / 75.0, 9), "x0.013333333");
  EXPECT_EQ(fixed(3.0, 6), "x3.000000");
}

TEST(NumberText, WidthPadsOnTheLeft) {
  EXPECT_EQ(fixed(5.25, 1, 6), "x   5.2");
  EXPECT_EQ(fixed(-45.06, 1, 6), "x -45.1");
  EXPECT_EQ(fixed(123456.7, 1, 6), "x123456.7");  // wider than the width: not cut
}

TEST(NumberText, NotANumberIsZero) {
  EXPECT_EQ(fixed(std::nan(""), 2), "x0.00");
  EXPECT_EQ(fixed(std::numeric_limits<double>::infinity(), 4), "x0.0000");
  EXPECT_EQ(fixed(-std::numeric_limits<double>::infinity(), 1, 5), "x  0.0");
}

namespace {

// What std::to_chars writes (the correctly rounded decimal): append_fixed's
// integer path must give the same characters for every value.
std::string by_to_chars(double v, int decimals) {
  char buf[400];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  return "x" + std::string(buf, r.ptr);
}

}  // namespace

TEST(NumberText, EqualsToCharsOnEveryKindOfValue) {
  std::mt19937_64 rng(20261220);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 16);
  long compared = 0;
  for (int i = 0; i < 400000; ++i) {
    const double v = unit(rng) * std::pow(10.0, exponent(rng));
    for (int d : {0, 1, 2, 4, 6, 9}) {
      ASSERT_EQ(fixed(v, d), by_to_chars(v, d)) << std::hexfloat << v << " " << d;
      ++compared;
    }
  }
  // Ties and values a rounding of v * 10^d could push across one.
  for (int k = -2000; k <= 2000; ++k) {
    for (int d = 0; d <= 9; ++d) {
      const double tie = (k + 0.5) / std::pow(10.0, d);
      for (double v : {tie, std::nextafter(tie, 1e300), std::nextafter(tie, -1e300)}) {
        ASSERT_EQ(fixed(v, d), by_to_chars(v, d)) << std::hexfloat << v << " " << d;
        ++compared;
      }
    }
  }
  // The bridge's own numbers: times of t_us / 1e6, angles in hundredths, ratios.
  for (std::int64_t t_us = 0; t_us < 3'000'000'000'000; t_us = t_us * 3 + 7)
    ASSERT_EQ(fixed(static_cast<double>(t_us) / 1e6, 6),
              by_to_chars(static_cast<double>(t_us) / 1e6, 6));
  for (int c = -18000; c <= 18000; ++c)
    ASSERT_EQ(fixed(c / 100.0, 2), by_to_chars(c / 100.0, 2)) << c;
  EXPECT_EQ(fixed(-0.0, 2), by_to_chars(-0.0, 2));
  EXPECT_EQ(fixed(0.125, 2), "x0.12");  // an exact tie: to even
  EXPECT_EQ(fixed(0.375, 2), "x0.38");
  EXPECT_EQ(fixed(1e20, 2), by_to_chars(1e20, 2));  // beyond the integer path
  EXPECT_EQ(fixed(2.5, 12), by_to_chars(2.5, 12));  // more decimals than it takes
  EXPECT_GT(compared, 2'000'000);
}

TEST(NumberText, UnsignedAsToCharsWritesIt) {
  std::vector<unsigned long long> values = {0, 9, 10, 99, 100, 18446744073709551615ull};
  for (unsigned long long p = 1; p <= 1'000'000'000'000'000'000ull; p *= 10)
    for (unsigned long long v : {p - 1, p, p + 1}) values.push_back(v);
  std::mt19937_64 rng(20261223);
  for (int i = 0; i < 100000; ++i) values.push_back(rng() >> (rng() % 64));
  for (const unsigned long long v : values) {
    char want[24], got[glovebridge::hal::kNumberRoom];
    const auto w = std::to_chars(want, want + sizeof want, v);
    const char* end = glovebridge::hal::write_unsigned(got, v);
    ASSERT_EQ(std::string(static_cast<const char*>(got), end), std::string(want, w.ptr)) << v;
    std::string s = "x";
    glovebridge::hal::append_unsigned(s, v);
    ASSERT_EQ(s, "x" + std::string(want, w.ptr)) << v;
  }
}

// hex_digit replaced the candump reader's hex_value and the USB report file's
// hex_digit, which agreed on every character: all 256 are checked against
// strtol's reading of a one-digit base-16 number.
TEST(NumberText, HexDigitIsEveryCharactersBase16Value) {
  for (int i = 0; i < 256; ++i) {
    const char c = static_cast<char>(i);
    const char text[2] = {c, '\0'};
    char* end = nullptr;
    const long v = std::strtol(text, &end, 16);
    const bool digit = c != '\0' && end == text + 1 && c != '+' && c != '-' && c != ' ';
    EXPECT_EQ(glovebridge::hal::hex_digit(c), digit ? static_cast<int>(v) : -1) << i;
  }
}

TEST(NumberText, ShortestReadsBackAndIsPrintfsGForShortValues) {
  // append_shortest: the number as typed.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> tenths(-1800, 1800);
  for (int i = 0; i < 5000; ++i) {
    const double v = tenths(rng) / (i % 2 ? 10.0 : 4.0);  // angles to 0.1 or 0.25 degree
    std::string s;
    append_shortest(s, v);
    char g[32];
    std::snprintf(g, sizeof g, "%g", v);
    ASSERT_EQ(s, g) << v;
  }
  std::uniform_real_distribution<double> any(-1e6, 1e6);
  for (int i = 0; i < 5000; ++i) {
    const double v = any(rng);
    std::string s;
    append_shortest(s, v);
    ASSERT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
  }
  std::string s;
  append_shortest(s, std::nan(""));
  append_shortest(s, -INFINITY);
  EXPECT_EQ(s, "00");
}

TEST(NumberText, HexIsPrintfsZeroPaddedLowercase) {
  for (unsigned long long v : {0ull, 0xfull, 0x5d70ull, 0x10000ull, 0xffffffffffffffffull}) {
    std::string s;
    glovebridge::hal::append_hex(s, v);
    char want[32];
    std::snprintf(want, sizeof want, "0x%04llx", v);
    EXPECT_EQ(s, want);
  }
  std::string eight;
  glovebridge::hal::append_hex(eight, 0x1f, 8);
  EXPECT_EQ(eight, "0x0000001f");
}

}  // namespace glovebridge::hal
