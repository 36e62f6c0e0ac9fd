// files::parse_finite replaced four readings of a decimal number: the model
// file's and the joint CSV's std::from_chars (the same code: the same results
// by construction, checked on the corpus below anyway) and the board file's
// strtod, which also took a leading '+', hex floats and, from a locale, another
// decimal point. Those are now refused in a board as they were in a model file:
// one number syntax for every file.
#include <gtest/gtest.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "glovebridge/files/number_parse.hpp"

namespace glovebridge::files {
namespace {

std::optional<double> old_from_chars(const std::string& tok) {
  double v = 0;
  auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (tok.empty() || ec != std::errc() || p != tok.data() + tok.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

std::optional<double> old_board_strtod(const std::string& v) {
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(x)) return std::nullopt;
  return x;
}

TEST(NumberParse, ReadsWhatTheModelFileTheCsvAndTheBoardRead) {
  std::vector<std::string> corpus = {"0",
                                     "-0",
                                     "1",
                                     "-7.25",
                                     "0.5",
                                     "1e3",
                                     "1E-3",
                                     "75",
                                     "3.0",
                                     ".5",
                                     "5.",
                                     "1e308",
                                     "1e309",
                                     "-1e400",
                                     "nan",
                                     "inf",
                                     "-inf",
                                     "",
                                     "1,5",
                                     "1.5x",
                                     "x",
                                     "--1",
                                     "1e",
                                     "0.1e-2",
                                     "12345678901234567890",
                                     "4.9e-324",
                                     "2.2250738585072014e-308"};
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> any(-1e6, 1e6);
  for (int i = 0; i < 2000; ++i) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, any(rng));
    corpus.emplace_back(buf, r.ptr);
  }
  for (const auto& s : corpus) {
    SCOPED_TRACE("'" + s + "'");
    const auto now = parse_finite(s);
    EXPECT_EQ(now, old_from_chars(s));  // the model file and the CSV
    // The board: the same, but where strtod's result was a subnormal (glibc
    // said ERANGE: refused before, read now, as the model file always did).
    const auto board = old_board_strtod(s);
    if (board || !now || std::fpclassify(*now) != FP_SUBNORMAL) {
      EXPECT_EQ(now, board);
    }
  }
  // What only the board's strtod took.
  for (const char* s : {"+1", "0x10", "0x1p3", " 1", "\t2", "infinity"}) {
    EXPECT_FALSE(parse_finite(s).has_value()) << s;
  }
  EXPECT_EQ(old_board_strtod("+1"), 1.0);
  EXPECT_EQ(old_board_strtod("0x10"), 16.0);
}

}  // namespace
}  // namespace glovebridge::files
