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

// 1 where nothing divides in hardware, not even 32 bits (armhf's ARMv7-A
// baseline): there every division is a libgcc loop, and the step's roots and
// divisions are done by multiplications instead (isqrt64_mul, Divisor64). The Cortex-M4 divides 32
// bits in hardware, and its libgcc's 64-bit division (about 45 instructions there) is cheaper than
// either. Chosen by measurement (docs/PERFORMANCE.md, issue 17); the same results either way.
#ifndef GLOVEBRIDGE_NO_DIVIDER
#if defined(__x86_64__) || defined(__aarch64__) || defined(__ARM_FEATURE_IDIV)
#define GLOVEBRIDGE_NO_DIVIDER 0
#else
#define GLOVEBRIDGE_NO_DIVIDER 1
#endif
#endif

// The start of isqrt64_mul's iteration: for the top byte i (64..255) of a
// normalised 32-bit u 2^32, 2^15 / sqrt((i + 1/2) / 256) rounded down, i.e.
// 2^30 / sqrt(u) at the byte's middle, shifted right by 15 (fits 16 bits):
// within 2^-8 of 2^30 / sqrt(u) anywhere in the byte.
constexpr std::array<std::uint16_t, 192> make_rsqrt_table() {
  std::array<std::uint16_t, 192> t{};
  for (std::uint64_t i = 64; i < 256; ++i)
    t[i - 64] = static_cast<std::uint16_t>(isqrt64((std::uint64_t{1} << 39) / (2 * i + 1)));
  return t;
}
inline constexpr std::array<std::uint16_t, 192> kRsqrtTable = make_rsqrt_table();

// floor(sqrt(v)) with multiplications only: for targets without any hardware
// divider (armhf's ARMv7-A baseline), where each of isqrt64_near's three 64-bit
// divisions is a libgcc call of about 290 instructions and a digit-by-digit
// root takes about 250 (24 steps of shifts and subtractions). v shifted left
// by an even 2k into [2^62, 2^64) has a top word h = u 2^32, u in [1/4, 1);
// y = 1/sqrt(u) in Q30 from the table (within 2^-8), two Newton steps
// y' = y (3 - u y^2) / 2 (the relative error e goes to about 1.5 e^2: 2^-15.4,
// then about 2^-29 with the truncations, either side), and
// sqrt(v) ~ h y / 2^(30 + k): within 1 of the root below 2^29 (the search's
// are below 2^27.5), 2 below 2^31 and 5 near 2^32 (measured, and exhaustively
// over every top word h by a review's check). Squares step the last units
// exactly.
constexpr std::uint32_t isqrt64_mul(std::uint64_t v) {
  if (v < 2) return static_cast<std::uint32_t>(v);
  const int k = std::countl_zero(v) / 2;
  const auto h = static_cast<std::uint32_t>((v << (2 * k)) >> 32);     // [2^30, 2^32)
  std::uint64_t y = std::uint64_t{kRsqrtTable[(h >> 24) - 64]} << 15;  // Q30, < 2^31
  for (int i = 0; i < 2; ++i) {
    const std::uint64_t y2 = (y * y) >> 30;            // Q30, <= 2^32
    const std::uint64_t uy2 = (h * y2) >> 32;          // Q30, about 2^30
    y = (y * ((std::uint64_t{3} << 30) - uy2)) >> 31;  // below 2^31 * 2^32
  }
  std::uint64_t x = ((h * y) >> 30) >> k;  // h y < 2^63
  if (x > 0xFFFFFFFFu) x = 0xFFFFFFFFu;
  while (x * x > v) --x;
  while (x < 0xFFFFFFFFu && (x + 1) * (x + 1) <= v) ++x;
  return static_cast<std::uint32_t>(x);
}

// The distance search's exact floor root: by multiplications where nothing
// divides in hardware, else from the table with three divisions.
constexpr std::uint32_t isqrt64_search(std::uint64_t v) {
#if GLOVEBRIDGE_NO_DIVIDER
  return isqrt64_mul(v);
#else
  return isqrt64_near(v);
#endif
}

// An integer strictly above sqrt(v) for the coarse pass's bound: where nothing
// divides in hardware the floor root plus one, by multiplications
// (sqrt_above32's one division would be a libgcc call there), else
// sqrt_above32. Either is at most 2 + sqrt(v) / 900 above the root (the
// ranges of docs/FIXED_POINT.md, "The distance search").
constexpr std::uint32_t root_above32(std::uint32_t v) {
#if GLOVEBRIDGE_NO_DIVIDER
  return isqrt64_mul(v) + 1;
#else
  return sqrt_above32(v);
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

// About n r / 2^(32 + shift) for a reciprocal r ~ 2^63 / (d 2^s) of d (shift
// = 31 - s, i.e. d's bits less one): n r / 2^32 = n_hi r + n_lo r / 2^32 as two
// 32 x 32 -> 64 multiplies, summed below 2^64 (r < 2^32). The estimate of
// n / d behind both divisions by a reciprocal below (divide_by_reciprocal's
// stored one, Divisor32's computed one).
constexpr std::uint64_t reciprocal_estimate(std::uint64_t n, std::uint32_t r, int shift) {
  const std::uint64_t hi = std::uint64_t{static_cast<std::uint32_t>(n >> 32)} * r;
  const std::uint64_t lo = (std::uint64_t{static_cast<std::uint32_t>(n)} * r) >> 32;
  return (hi + lo) >> shift;
}

// floor(n / d) for d >= 1 and n < d * 2^32, with r = reciprocal32(d).
constexpr std::uint32_t divide_by_reciprocal(std::uint64_t n, std::uint32_t d, std::uint32_t r) {
  std::uint64_t q = reciprocal_estimate(n, r, bit_length(d) - 1);
  while ((q + 1) * d <= n) ++q;  // (q + 1) d <= n < 2^64
  return static_cast<std::uint32_t>(q);
}

// Division with no divide instruction at all, for the step's divisions by a
// divisor that changes every frame (the motion mix, the natural method's
// filter and smoothing) on targets where a 64-bit division is a libgcc loop of
// about 290 instructions (armhf, whose ARMv7-A baseline has no divider; the
// step's code takes it through Divisor64, below). make_divisor32
// takes d (1 <= d < 2^32) shifted left until its top bit is set, dn = d 2^s,
// and finds r ~ 2^63 / dn (in (2^31, 2^32]) by three Newton steps
// r' = r + r (2^63 - dn r) / 2^63 from the line 48/17 - 32/17 D that is within
// 1/17 of 1/D on [1/2, 1) (D = dn / 2^32): the relative error squares each
// step, 1/17 -> 2^-8.2 -> 2^-16.4 -> 2^-32.7, and each step's truncations add at
// most 2 units: r is 0 to 2 units below floor(2^63 / dn) (checked for every
// normalised divisor; IntMath.DivisionWithoutADividerIsExact checks 20,000).
// divide() takes its quotient from r twice (the first estimate, then the
// estimate's remainder), each within n / d 2^-29 + 3 of the truth, and steps
// the last units with the exact remainder n - q d: the exact floor(n / d) for
// every n < 2^64, whatever r's last units are. (Newton's iteration for the
// reciprocal: e.g. Granlund and Montgomery, "Division by invariant integers
// using multiplication", PLDI 1994.)
struct Divisor32 {
  std::uint32_t d = 1;
  int shift = 31;       // 31 - s
  std::uint32_t r = 0;  // ~ 2^63 / (d 2^s), at most 2^32 - 1
};

constexpr Divisor32 make_divisor32(std::uint32_t d) {
  const int s = std::countl_zero(d);
  const std::uint64_t dn = std::uint64_t{d} << s;  // [2^31, 2^32)
  // 48/17 2^31 and 32/17 2^31, rounded: r0 = (48/17 - 32/17 D) 2^31.
  constexpr std::uint64_t kC1 = 6063483241u, kC2 = 4042322161u;
  std::uint64_t r = kC1 - ((kC2 * dn) >> 32);
  for (int i = 0; i < 3; ++i) {
    // dn r within 2^63 (1 +- 1/17): f fits, |f| / 2^31 < 2^28, r f / 2^31 < 2^61.
    const auto f = static_cast<std::int64_t>((std::uint64_t{1} << 63) - dn * r);
    r = static_cast<std::uint64_t>(static_cast<std::int64_t>(r) +
                                   ((static_cast<std::int64_t>(r) * (f >> 31)) >> 32));
  }
  // Only dn = 2^31 has 2^63 / dn = 2^32; one unit less keeps r 32-bit (and the
  // estimate's sum below 2^64) at a cost divide() absorbs.
  return {d, 31 - s, static_cast<std::uint32_t>(r > 0xFFFFFFFFu ? 0xFFFFFFFFu : r)};
}

// About n / d from r (reciprocal_estimate): within n / d 2^-29 + 3 of the truth
// either way.
constexpr std::uint64_t divisor32_estimate(std::uint64_t n, const Divisor32& v) {
  return reciprocal_estimate(n, v.r, v.shift);
}

// floor(n / d) for any 64-bit n, exactly.
constexpr std::uint64_t divide(std::uint64_t n, const Divisor32& v) {
  std::uint64_t q = divisor32_estimate(n, v);
  // The remainder of the estimate: |n - q d| <= n 2^-29 + 3 d < 2^36 + 2^34.
  auto rem = static_cast<std::int64_t>(n - q * v.d);
  if (rem >= static_cast<std::int64_t>(v.d) || rem < 0) {
    const std::uint64_t a = static_cast<std::uint64_t>(rem < 0 ? -rem : rem);
    const std::uint64_t dq = divisor32_estimate(a, v);  // within 3 of a / d
    q = rem < 0 ? q - dq : q + dq;
    rem = static_cast<std::int64_t>(n - q * v.d);
  }
  for (; rem < 0; rem += v.d) --q;
  for (; rem >= static_cast<std::int64_t>(v.d); rem -= v.d) ++q;
  return q;
}

// A divisor below 2^61 for the step's divisions, and floor(n / d) by it,
// exactly. Divisor64 is MulDivisor64 where nothing divides in hardware
// (GLOVEBRIDGE_NO_DIVIDER), else the compiler's division (the same code as
// n / d). MulDivisor64 is Divisor32 on d's top 32 bits, D = d >> t (all of d
// below 2^32, exact), and an exact correction: with n' = n >> t, n' / D is
// within max(n' / D^2, 1 / D) + 1 < 3 of n / d for t >= 1 (D >= 2^31,
// n' < 2^(64 - t)), so q d stays within 3 d of n (below 2^63: signed) and the
// remainder steps q in at most three. Both are built on every target, so the
// tests check the multiply-only one everywhere.
struct MulDivisor64 {
  std::uint64_t d = 1;
  int t = 0;  // d >> t below 2^32, with its top bit set when t > 0
  Divisor32 top{};
};

constexpr MulDivisor64 make_mul_divisor64(std::uint64_t d) {
  const int t = bit_length(d) > 32 ? bit_length(d) - 32 : 0;
  return {d, t, make_divisor32(static_cast<std::uint32_t>(d >> t))};
}

constexpr std::uint64_t divide(std::uint64_t n, const MulDivisor64& v) {
  std::uint64_t q = divide(n >> v.t, v.top);
  if (v.t == 0) return q;
  const auto d = static_cast<std::int64_t>(v.d);
  auto rem = static_cast<std::int64_t>(n - q * v.d);
  for (; rem < 0; rem += d) --q;
  for (; rem >= d; rem -= d) ++q;
  return q;
}

struct HardwareDivisor64 {
  std::uint64_t d = 1;
};

constexpr std::uint64_t divide(std::uint64_t n, const HardwareDivisor64& v) { return n / v.d; }

#if GLOVEBRIDGE_NO_DIVIDER
using Divisor64 = MulDivisor64;
constexpr Divisor64 make_divisor64(std::uint64_t d) { return make_mul_divisor64(d); }
#else
using Divisor64 = HardwareDivisor64;
constexpr Divisor64 make_divisor64(std::uint64_t d) { return {d}; }
#endif

}  // namespace glovebridge::core
