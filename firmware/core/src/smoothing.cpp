#include "glovebridge/core/smoothing.hpp"

#include "glovebridge/core/int_math.hpp"

namespace glovebridge::core {
namespace {

constexpr std::int64_t kTwoPiQ16 = 411775;  // 2 pi in Q16
// The cut-off is held below 5,000 Hz (far above any frame rate, so alpha is
// then within 0.3 % of 1 at 75 Hz): omega stays below 2^31 in Q16, and alpha
// can be computed in Q32, fine enough for a jump across the whole range.
constexpr std::int64_t kMaxCutoffQ16 = std::int64_t{5000} << 16;

}  // namespace

void smooth_sensors(const Smoothing& p, NaturalState& st, Sensors& s) {
  if (!st.primed) {
    st.s_hat = s;
    st.speed_hat = Sensors{};
    return;
  }
  const std::int64_t rate = p.rate_hz;
  for (int f = 0; f < kFingers; ++f) {
    const std::int64_t x = s[f].raw;
    const std::int64_t xh = st.s_hat[f].raw;
    // The speed of the residual (S minus the smoothed S), not of S itself: it
    // stays high until the output has caught up with a real movement, and it
    // is what the filter's lag is made of. |x - xh| < 2^27 (Q16 inside +-512
    // deg... plus one step), times rate < 2^16: saturated to 32 bits.
    const std::int64_t speed = saturate32((x - xh) * rate);
    const std::int64_t sh = st.speed_hat[f].raw;
    // d_alpha Q30 times a difference below 2^32: below 2^62.
    const std::int32_t sp = saturate32(sh + round_shift(p.d_alpha.raw * (speed - sh), 30));
    st.speed_hat[f] = Q16::from_raw(sp);
    const std::int64_t mag = sp < 0 ? -std::int64_t{sp} : std::int64_t{sp};
    // fc = min_cutoff + beta |speed| (Q16 Hz); omega = 2 pi fc (Q16 rad/s, < 2^31).
    std::int64_t fc = p.min_cutoff_hz.raw + round_shift(p.beta.raw * mag, 24);  // < 2^62 before
    if (fc > kMaxCutoffQ16) fc = kMaxCutoffQ16;
    const std::int64_t omega = round_shift(kTwoPiQ16 * fc, 16);
    // alpha = omega / (omega + rate) in Q32, in [0, 1]; alpha * (x - xh) < 2^59.
    const std::int64_t den = omega + (rate << 16);
    // With omega >= 0 (a model file's cut-offs are positive) the quotient goes
    // through Divisor64 (int_math.hpp: by multiplications on armhf, issue 17).
    std::int64_t alpha = std::int64_t{1} << 32;
    if (den > 0 && omega >= 0)
      alpha = static_cast<std::int64_t>(divide(static_cast<std::uint64_t>(omega) << 32,
                                               make_divisor64(static_cast<std::uint64_t>(den))));
    else if (den > 0)
      alpha = (omega << 32) / den;
    const std::int64_t next = xh + round_shift(alpha * (x - xh), 32);
    st.s_hat[f] = Q16::from_raw(saturate32(next));
    s[f] = st.s_hat[f];
  }
}

}  // namespace glovebridge::core
