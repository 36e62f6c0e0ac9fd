#include "glovebridge/core/motion_mix.hpp"

#include "glovebridge/core/int_math.hpp"

namespace glovebridge::core {

void mix_ratios(const Distances& l, int count, Ratios& r) {
  r = Ratios{};
  if (count <= 0) return;
  constexpr std::int32_t kOne = 1 << 16;
  int hits = 0;
  for (int p = 0; p < count; ++p) hits += (l[p] == 0);
  if (hits > 0) {
    // Exact hits share ratio 1; the remainder of an uneven split goes to the first.
    std::int32_t share = kOne / hits, rest = kOne - share * hits;
    for (int p = 0; p < count; ++p) {
      if (l[p] != 0) continue;
      r[p] = Q16::from_raw(share + rest);
      rest = 0;
    }
    return;
  }
  // 1/l_p as 2^46 / l_p (l_p >= 1 in Q16, so each <= 2^46 and the sum of up to
  // 16 <= 2^50); ratio = inv_p * 2^16 / sum fits in 63 bits. The divisions by
  // Divisor64 (int_math.hpp): n / d, or its exact quotient by multiplications
  // where nothing divides in hardware (armhf: six libgcc divisions were 1,700
  // of its 10,100 instructions a paper step; issue 17). inv is not
  // cleared first: only [0, count) is read (a clear is a memset call on armhf).
  std::array<std::uint64_t, kMaxMotions> inv;
  std::uint64_t sum = 0;
  for (int p = 0; p < count; ++p) {
    inv[p] = divide(std::uint64_t{1} << 46, make_divisor64(l[p]));
    sum += inv[p];
  }
  const Divisor64 by_sum = make_divisor64(sum);
  std::int32_t total = 0;
  int largest = 0;
  for (int p = 0; p < count; ++p) {
    const std::uint64_t q = divide((inv[p] << 16) + sum / 2, by_sum);
    r[p] = Q16::from_raw(static_cast<std::int32_t>(q));
    total += r[p].raw;
    if (r[p].raw > r[largest].raw) largest = p;
  }
  // Rounding leaves the sum a few LSB off 1.0; the largest ratio absorbs it so
  // that blended coefficients stay an exact convex combination.
  r[largest] = Q16::from_raw(r[largest].raw + (kOne - total));
}

}  // namespace glovebridge::core
