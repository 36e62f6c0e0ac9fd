#include "glovebridge/core/mix_filter.hpp"

#include "glovebridge/core/exp_fixed.hpp"
#include "glovebridge/core/int_math.hpp"

namespace glovebridge::core {

bool hand_open(const MixFilter& p, const Sensors& s) {
  if (p.reset_d2 <= 0) return false;
  // S is clamped to the sensor limit (512 deg) and model::compile holds the
  // open hand inside it: each difference is below 2^26 in Q16, five squares
  // below 2^55.
  std::int64_t d2 = 0;
  for (int f = 0; f < kFingers; ++f) {
    const std::int64_t d = std::int64_t{s[f].raw} - p.open[f].raw;
    d2 += d * d;
  }
  return d2 < p.reset_d2;
}

void filter_mix(const MixFilter& p, const Distances& l, const Sensors& s, int count,
                NaturalState& st, Ratios& r) {
  r = Ratios{};
  if (count <= 0) return;
  constexpr std::int64_t kOne30 = std::int64_t{1} << 30;
  const bool weighted = count > 1 && p.restart[0] != 0;
  if (!st.primed || hand_open(p, s)) {
    st.belief = {};
    for (int q = 0; q < count; ++q)
      st.belief[q] = weighted ? p.restart[q] : static_cast<std::int32_t>(kOne30 / count);
  }
  // Squared distances in Q32 deg^2: l < 2^28 in Q16, so l^2 < 2^56.
  std::array<std::int64_t, kMaxMotions> l2{};
  std::int64_t l2_min = INT64_MAX;
  for (int q = 0; q < count; ++q) {
    l2[q] = std::int64_t{l[q]} * l[q];
    if (l2[q] < l2_min) l2_min = l2[q];
  }
  // 2 sigma^2 in Q16 deg^2 (sigma <= 512 deg: below 2^35); Q32 / Q16 gives Q16.
  const std::int64_t sigma = p.sigma.raw;
  const std::int64_t two_var_q16 = (2 * sigma * sigma) >> 16;
  const std::int64_t two_var = two_var_q16 > 0 ? two_var_q16 : 1;
  // The divisions through Divisor64 (int_math.hpp): n / d, or the same
  // quotient by multiplications where nothing divides in hardware (armhf).
  const Divisor64 by_var = make_divisor64(static_cast<std::uint64_t>(two_var));
  const Divisor64 by_others = make_divisor64(count > 1 ? static_cast<std::uint64_t>(count - 1) : 1);
  const std::int64_t stay = p.stay.raw;  // Q30
  std::array<std::uint64_t, kMaxMotions> post{};
  std::uint64_t sum = 0;
  for (int q = 0; q < count; ++q) {
    // x = (l2 - l2_min) / (2 sigma^2) in Q16; the likelihood e^-x in Q30.
    // Rounded, not truncated: with stay near 1 the belief remembers about
    // 1 / (1 - stay) frames, and a bias of one LSB on every frame would add up
    // over that memory; rounding errors of either sign do not.
    const std::uint64_t x =
        divide(static_cast<std::uint64_t>(l2[q] - l2_min + two_var / 2), by_var);  // >= 0
    const std::uint32_t like =
        exp_neg_q30(x > UINT32_MAX ? UINT32_MAX : static_cast<std::uint32_t>(x));
    const std::int64_t b = st.belief[q];
    // Prior (Q30): stay in q, or arrive from any other motion evenly (by the
    // restart weights with variants, MixFilter). Each product is below 2^60.
    std::int64_t prior = b;
    if (weighted) {  // stay b + (1 - stay) w: two Q60 products below 2^60
      prior = round_shift(stay * b + (kOne30 - stay) * p.restart[q], 30);
    } else if (count > 1) {
      // stay and b in [0, 1] (Q30) make the arrival term >= 0.
      const std::int64_t arrive = (kOne30 - stay) * (kOne30 - b);
      const std::int64_t share =
          arrive >= 0
              ? static_cast<std::int64_t>(divide(static_cast<std::uint64_t>(arrive), by_others))
              : arrive / (count - 1);
      prior = round_shift(stay * b + share, 30);
    }
    if (prior < 0) prior = 0;
    // prior Q30 * likelihood Q30 is Q60 (< 2^60), kept as Q30 (<= 2^30).
    post[q] = (static_cast<std::uint64_t>(prior) * like + (std::uint64_t{1} << 29)) >> 30;
    sum += post[q];
  }
  if (sum == 0) {  // every prior 0 (stay = 1 and a certain belief elsewhere): restart
    for (int q = 0; q < count; ++q) {
      post[q] = l2[q] == l2_min ? 1 : 0;
      sum += post[q];
    }
  }
  std::int64_t total = 0, total16 = 0;
  int largest = 0;
  const Divisor64 by_sum = make_divisor64(sum);  // sum <= count 2^30
  for (int q = 0; q < count; ++q) {
    // post <= 2^30, shifted by 30: below 2^60.
    const std::uint64_t v = divide((post[q] << 30) + sum / 2, by_sum);
    st.belief[q] = static_cast<std::int32_t>(v);
    total += st.belief[q];
    if (st.belief[q] > st.belief[largest]) largest = q;
  }
  // Rounding leaves the sums a few LSB off 1.0; the largest absorbs it, in the
  // belief and in the Q16 ratios reported from it.
  st.belief[largest] = static_cast<std::int32_t>(st.belief[largest] + (kOne30 - total));
  for (int q = 0; q < count; ++q) {
    r[q] = Q16::from_raw(static_cast<std::int32_t>(round_shift(st.belief[q], 14)));
    total16 += r[q].raw;
  }
  r[largest] = Q16::from_raw(static_cast<std::int32_t>(r[largest].raw + (65536 - total16)));
}

}  // namespace glovebridge::core
