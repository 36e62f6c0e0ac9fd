#include "glovebridge/hal/number_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>

namespace glovebridge::hal {
namespace {

constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
// 10^0 to 10^19 (the largest power of ten below 2^64).
constexpr auto kPow10Int = [] {
  std::array<std::uint64_t, 20> t{};
  std::uint64_t v = 1;
  for (auto& e : t) {
    e = v;
    v *= 10;
  }
  return t;
}();

// "00" to "99": two digits per division halve the loop of a number's digits.
constexpr auto kTwoDigits = [] {
  std::array<char, 200> t{};
  for (int i = 0; i < 100; ++i) {
    t[static_cast<std::size_t>(2 * i)] = static_cast<char>('0' + i / 10);
    t[static_cast<std::size_t>(2 * i + 1)] = static_cast<char>('0' + i % 10);
  }
  return t;
}();

// Two digits of v < 100 ending just before p.
inline char* put_two(char* p, std::uint32_t v) {
  p -= 2;
  std::memcpy(p, &kTwoDigits[2 * v], 2);
  return p;
}

// v's digits ending just before end, four per step while v >= 10^4 (one
// division by 10^4, a multiply, and two two-digit table reads: half the
// instructions of a division by 100 per pair), at least min_digits of them.
inline char* digits_before(char* end, std::uint64_t v, int min_digits) {
  char* p = end;
  while (v >= 10000) {
    const std::uint64_t q = v / 10000;
    const auto r = static_cast<std::uint32_t>(v - q * 10000);
    v = q;
    p = put_two(p, r % 100);
    p = put_two(p, r / 100);
  }
  const auto w = static_cast<std::uint32_t>(v);
  if (w >= 100) {
    p = put_two(p, w % 100);
    if (w >= 1000) {
      p = put_two(p, w / 100);
    } else {
      *--p = static_cast<char>('0' + w / 100);
    }
  } else if (w >= 10) {
    p = put_two(p, w);
  } else {
    *--p = static_cast<char>('0' + w);
  }
  while (end - p < min_digits) *--p = '0';
  return p;
}

// Decimal digits of n written left to right at out, exactly `count` of them
// (n < 10^count; zero-padded on the left); returns the end.
inline char* put_digits(char* out, std::uint64_t n, int count) {
  digits_before(out + count, n, count);
  return out + count;
}

// Number of decimal digits of n (1 for 0).
inline int digit_count(std::uint64_t n) {
  // The frame's numbers are mostly below 10^4: tested first, without the table.
  if (n < 100) return n < 10 ? 1 : 2;
  if (n < 10000) return n < 1000 ? 3 : 4;
  int k = 5;
  while (k < 20 && n >= kPow10Int[static_cast<std::size_t>(k)]) ++k;
  return k;
}

// The frame's numbers (angles with 2 decimals, ratios and curls with 4, times
// with 6) by integer arithmetic: |v| * 10^decimals is rounded to an integer n
// and n's digits are written with the point put back. That is exactly what
// std::to_chars gives (the correctly rounded decimal, ties to even) whenever
// the product's own rounding cannot move it across a half: x = fl(|v| 10^d) is
// within x * 2^-53 of the exact product, so when x's fraction is further than
// x * 2^-52 from 0.5 both round to the same n. Otherwise (a tie or nearly one,
// or |x| >= 1e15), nullptr: the caller uses std::to_chars, a tenth of whose cost
// this is (docs/PERFORMANCE.md, the whole frame). Written left to right at out
// (room for kNumberRoom characters): the digit count is known before the first.
template <int D>
char* fixed_by_integers(char* out, double v) {
  constexpr std::uint64_t kScale = kPow10Int[D];  // a constant: n / kScale is a multiply
  const double x = std::fabs(v) * kPow10[D];
  if (!(x < 1e15)) return nullptr;
  // x < 2^53: the conversion truncates, which for x >= 0 is the floor, and
  // the fraction is exact. (std::floor is a libm call on baseline x86-64.)
  const auto whole = static_cast<std::int64_t>(x);
  const double frac = x - static_cast<double>(whole);
  if (std::fabs(frac - 0.5) <= x * 0x1p-52) return nullptr;
  const std::uint64_t n = static_cast<std::uint64_t>(whole) + (frac > 0.5 ? 1 : 0);
  char* p = out;
  if (std::signbit(v)) *p++ = '-';  // as printf and to_chars: "-0.00" for -0.001
  const std::uint64_t ip = n / kScale;
  p = put_digits(p, ip, digit_count(ip));
  if constexpr (D > 0) {
    *p++ = '.';
    p = put_digits(p, n - ip * kScale, D);
  }
  return p;
}

// fixed_by_integers<D> for the run-time decimals count (D = 0..9, kPow10's
// range; nullptr for another). A chain of compile-time cases, which the
// compiler inlines, not a table of function pointers: the indirect call cost
// the whole frame 300 instructions (benchmarks/callgrind_frame.sh: 19,874 a
// frame with the chain, 20,195 with the table, the budget 20,000).
template <int D = 0>
char* fixed_by_integers(char* out, double v, int decimals) {
  if constexpr (D < static_cast<int>(std::size(kPow10))) {
    if (decimals == D) return fixed_by_integers<D>(out, v);
    return fixed_by_integers<D + 1>(out, v, decimals);
  } else {
    return nullptr;
  }
}

}  // namespace

char* put_digits_before(char* end, unsigned long long v, int min_digits) {
  return digits_before(end, v, min_digits);
}

char* write_fixed(char* out, double v, int decimals) {
  if (!std::isfinite(v)) v = 0;
  if (char* end = fixed_by_integers(out, v, decimals)) return end;
  // std::to_chars gives printf("%.*f")'s digits (both exact) at a tenth of
  // printf's cost: glibc's printf_fp was half of a whole bridge frame's
  // instructions (docs/PERFORMANCE.md). kNumberRoom holds any double below
  // 1e40 with up to 20 decimals; a longer one (none of ours) is written as 0
  // rather than cut.
  const auto r = std::to_chars(out, out + kNumberRoom, v, std::chars_format::fixed, decimals);
  if (r.ec == std::errc()) return r.ptr;
  *out = '0';
  return out + 1;
}

char* write_unsigned(char* out, unsigned long long v) { return put_digits(out, v, digit_count(v)); }

void append_fixed(std::string& s, double v, int decimals, int width) {
  char buf[kNumberRoom];
  char* const end = write_fixed(buf, v, decimals);
  const int len = static_cast<int>(end - buf);
  if (width > len) s.append(static_cast<std::size_t>(width - len), ' ');
  s.append(buf, end);
}

void append_shortest(std::string& s, double v) {
  char buf[kNumberRoom];
  const auto r = std::isfinite(v) ? std::to_chars(buf, buf + kNumberRoom, v)
                                  : std::to_chars_result{buf, std::errc::invalid_argument};
  if (r.ec != std::errc()) {
    s += '0';
    return;
  }
  s.append(buf, r.ptr);
}

void append_hex(std::string& s, unsigned long long v, int digits) {
  char buf[16];
  int n = 0;
  do {
    buf[n++] = "0123456789abcdef"[v & 15];
    v >>= 4;
  } while (v != 0 || n < digits);
  s += "0x";
  while (n > 0) s += buf[--n];
}

void append_unsigned(std::string& s, unsigned long long v) {
  char buf[kNumberRoom];
  s.append(buf, write_unsigned(buf, v));
}

}  // namespace glovebridge::hal
