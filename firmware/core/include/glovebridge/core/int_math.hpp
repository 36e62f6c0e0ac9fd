#pragma once
// Integer square roots and helpers, written out so that no float hides in the core.
#include <array>
#include <bit>
#include <cstdint>

namespace glovebridge::core {

// Number of significant bits: bit_length(0) = 0, bit_length(1) = 1, bit_length(255) = 8.
constexpr int bit_length(std::uint64_t v) { return static_cast<int>(std::bit_width(v)); }

// floor(sqrt(v)) by Newton's iteration from any start x0 >= floor(sqrt(v)).
// From such a start the integer step floor((x + v / x) / 2) never goes below
// the floor root (AM-GM) and strictly decreases while above it, so the first
// step that does not decrease ends on the root. A start close above the root
// saves steps.
constexpr std::uint32_t isqrt64_from(std::uint64_t v, std::uint64_t x0) {
  if (v < 2) return static_cast<std::uint32_t>(v);
  std::uint64_t x = x0;
  for (;;) {
    const std::uint64_t y = (x + v / x) >> 1;
    if (y >= x) break;
    x = y;
  }
  return static_cast<std::uint32_t>(x);
}

// The power of two 2^ceil(bits/2): above sqrt(v), and at most twice it.
constexpr std::uint64_t sqrt_start(std::uint64_t v) {
  return std::uint64_t{1} << ((bit_length(v) + 1) / 2);
}

// floor(sqrt(v)) for any 64-bit v, in about six steps for 64-bit inputs.
constexpr std::uint32_t isqrt64(std::uint64_t v) { return isqrt64_from(v, sqrt_start(v)); }

// The root table's size, 2^bits entries: 256 (8 bits) by default; the
// microcontroller build takes 64 (6 bits), 384 bytes less flash, for a start
// up to 3.7 % above the root instead of 1.3 % (the roots below stay exact;
// the searches' bounds are only a little looser). Chosen by flash
// (docs/PERFORMANCE.md, issue 17: the 5-motion model in 16 KiB less 2 KiB).
#ifndef GLOVEBRIDGE_SQRT_TABLE_BITS
#define GLOVEBRIDGE_SQRT_TABLE_BITS 8
#endif
inline constexpr int kSqrtTableBits = GLOVEBRIDGE_SQRT_TABLE_BITS;
static_assert(kSqrtTableBits >= 4 && kSqrtTableBits <= 12, "root table: 16..4096 entries");

// ceil(16 sqrt(i + 1)) for i = 0..2^bits - 1 (the root of 256 (i + 1),
// rounded up): the table behind sqrt_table_start.
template <int Bits>
constexpr std::array<std::uint16_t, (1u << Bits)> make_sqrt_table() {
  std::array<std::uint16_t, (1u << Bits)> t{};
  for (std::uint64_t i = 0; i < t.size(); ++i)
    t[i] = static_cast<std::uint16_t>(isqrt64(256 * (i + 1) - 1) + 1);
  return t;
}
template <int Bits>
inline constexpr std::array<std::uint16_t, (1u << Bits)> kSqrtTableOf = make_sqrt_table<Bits>();

// A start above sqrt(v) for v >= 1: the top bits - 1 or bits bits of v
// (shifted by an even e) give, from the table, 16 sqrt(top + 1) >=
// 16 sqrt(v / 2^e) rounded up, so ceil(table[top] 2^(e/2) / 16) is above
// sqrt(v): for e > 0 (then top >= 2^(bits - 2)) by at most 6.3 % with 8 bits
// and 12.5 % with 6 (the rounding up, just above 2^bits), 1.3 % and 3.7 % from
// v = 2^16 on (IntMath.TableStartIsCloseAboveTheRoot), and by less than
// 1 + sqrt(v) when e = 0 (v < 2^bits).
template <int Bits = kSqrtTableBits>
constexpr std::uint64_t sqrt_table_start(std::uint64_t v) {
  const int b = bit_length(v);
  const int e = b > Bits ? (b - Bits + 1) & ~1 : 0;
  return ((std::uint64_t{kSqrtTableOf<Bits>[v >> e]} << (e / 2)) + 15) >> 4;
}

// An integer strictly above sqrt(v), by at most 2 + sqrt(v) / 5000 (8-bit
// table; / 900 with 6 bits), for any 32-bit v, with one division: one Newton
// step from the table start keeps x >= floor(sqrt(v)) (AM-GM) and takes the
// ratio to below 1 + 1.3e-4 (1.1e-3) (or, for v < 2^bits, within 2 of the
// root). For thresholds, where being above is what counts and the exact root
// would cost a loop with a division per step.
template <int Bits = kSqrtTableBits>
constexpr std::uint32_t sqrt_above32(std::uint32_t v) {
  if (v == 0) return 1;
  const auto x0 = static_cast<std::uint32_t>(sqrt_table_start<Bits>(v));
  return ((x0 + v / x0) >> 1) + 1;
}

// floor(sqrt(v)) for any 64-bit v, with three divisions and no test per step:
// from the table start (ratio to the root at most 2), three Newton steps take
// the ratio below 1.0003 (small v, root < 16) or 1 + 1e-14 (otherwise, from
// 1.037 or closer), so x is the floor root or one above it (the root is below
// 2^32: within 1e-4); one square decides.
template <int Bits = kSqrtTableBits>
constexpr std::uint32_t isqrt64_near(std::uint64_t v) {
  if (v == 0) return 0;
  std::uint64_t x = sqrt_table_start<Bits>(v);
  for (int i = 0; i < 3; ++i) x = (x + v / x) >> 1;
  if (x > UINT32_MAX) x = UINT32_MAX;  // still >= floor(sqrt(v)); x * x fits
  return static_cast<std::uint32_t>(x * x > v ? x - 1 : x);
}

// floor(sqrt(v)) digit by digit (two bits of v per step, no division): for
// targets without any hardware divider (armhf's ARMv7-A baseline), where each
// of isqrt64_near's three 64-bit divisions is a libgcc call of about 290
// instructions and these 28 or so steps of shifts and subtractions cost less.
constexpr std::uint32_t isqrt64_bits(std::uint64_t v) {
  if (v == 0) return 0;
  std::uint64_t rem = v, root = 0;
  std::uint64_t bit = std::uint64_t{1} << ((bit_length(v) - 1) & ~1);  // largest 4^k <= v
  while (bit != 0) {
    if (rem >= root + bit) {
      rem -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<std::uint32_t>(root);
}

// The distance search's exact floor root: by digits where nothing divides in
// hardware (not even 32 bits: the Cortex-M4 does, and its libgcc's 64-bit
// division uses it), else from the table with three divisions. The same
// result either way. Chosen by measurement (docs/PERFORMANCE.md, issue 17).
#ifndef GLOVEBRIDGE_SQRT_BY_DIGITS
#if defined(__x86_64__) || defined(__aarch64__) || defined(__ARM_FEATURE_IDIV)
#define GLOVEBRIDGE_SQRT_BY_DIGITS 0
#else
#define GLOVEBRIDGE_SQRT_BY_DIGITS 1
#endif
#endif
constexpr std::uint32_t isqrt64_search(std::uint64_t v) {
#if GLOVEBRIDGE_SQRT_BY_DIGITS
  return isqrt64_bits(v);
#else
  return isqrt64_near(v);
#endif
}

// Division by a stored reciprocal, for targets whose 64-bit division is a
// library call (armhf's and the Cortex-M4's libgcc: about a hundred
// instructions each): two 32 x 32 -> 64 multiplies and a correction, with the
// same exact quotient. For d of b bits, r = reciprocal32(d) =
// floor((2^(31 + b) - 1) / d), in (2^31, 2^32). With k = 31 + b, r < 2^k / d,
// so q = floor(n r / 2^k) is never above floor(n / d); and r > 2^k / d - 2, so
// it is below by less than 1 + 2 n / 2^k: at most one for the search's n < d^2
// and n < d 2^24 (d < 2^29), a few for any n < d 2^32. The loop adds what is
// missing: exact for every n < d 2^32.
constexpr std::uint32_t reciprocal32(std::uint32_t d) {
  if (d == 0) return 0;
  const int b = bit_length(d);
  return static_cast<std::uint32_t>(((std::uint64_t{1} << (31 + b)) - 1) / d);
}

// floor(n / d) for d >= 1 and n < d * 2^32, with r = reciprocal32(d).
constexpr std::uint32_t divide_by_reciprocal(std::uint64_t n, std::uint32_t d, std::uint32_t r) {
  const int b = bit_length(d);
  // n r / 2^32 = (n_hi r) + (n_lo r) / 2^32, summed without losing a carry.
  const std::uint64_t lo = (n & 0xFFFFFFFFu) * r;
  const std::uint64_t hi = (n >> 32) * r;
  std::uint64_t q = (hi + (lo >> 32)) >> (b - 1);
  while ((q + 1) * d <= n) ++q;  // (q + 1) d <= n < 2^64
  return static_cast<std::uint32_t>(q);
}

}  // namespace glovebridge::core
