#include "glovebridge/core/natural.hpp"

namespace glovebridge::core {

bool map_joints(const Model& m, const Ratios& r, const Sensors& s, Angles& out) {
  bool held = false;
  for (int j = 0; j < kJoints; ++j) {
    std::int64_t acc = 0;  // sum of ratio Q16 * angle Q16: Q32
    for (int p = 0; p < m.motion_count; ++p) {
      if (r[p].raw == 0) continue;
      const JointMap& map = m.map[p];
      // bias Q16 << 16 and w Q16 * S Q16 are Q32; |w| <= 64 and |S| <= 512 keep
      // each product below 2^47 and the sum of six below 2^50.
      std::int64_t a = std::int64_t{map.bias[j].raw} << 16;
      for (int f = 0; f < kFingers; ++f) a += std::int64_t{map.w[j][f].raw} * s[f].raw;
      acc += std::int64_t{r[p].raw} * saturate32(round_shift(a, 16));
    }
    // The ratios sum to 1, so acc / 2^16 lies between the motions' angles.
    const Q16 v = Q16::from_raw(saturate32(round_shift(acc, 16)));
    const Q16 c = clamp(v, m.angle_min[j], m.angle_max[j]);
    held |= c != v;
    out[j] = c;
  }
  return held;
}

}  // namespace glovebridge::core
