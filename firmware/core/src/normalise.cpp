#include "glovebridge/core/normalise.hpp"

namespace glovebridge::core {

bool normalise(const Calibration& cal, const Counts& counts, Sensors& s) {
  constexpr std::int64_t kLimit = std::int64_t{kSensorLimitDeg} << 16;
  bool clamped = false;
  for (int f = 0; f < kFingers; ++f) {
    std::int64_t c = counts[f];
    if (c > kMaxCount) {
      c = kMaxCount;
      clamped = true;
    }
    // gain Q24 * counts Q0 = Q24; to Q16, then add the Q16 offset. |gain| < 128 and
    // c < 4096 keep the product under 2^43: no overflow before the clamp.
    std::int64_t v = round_shift(std::int64_t{cal.gain[f].raw} * c, 8) + cal.offset[f].raw;
    if (v > kLimit || v < -kLimit) {
      v = v > 0 ? kLimit : -kLimit;
      clamped = true;
    }
    s[f] = Q16::from_raw(static_cast<std::int32_t>(v));
  }
  return clamped;
}

}  // namespace glovebridge::core
