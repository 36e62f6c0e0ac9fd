#include "glovebridge/core/baseline.hpp"

namespace glovebridge::core {

void baseline_angles(const Model& model, const Sensors& s, Angles& out) {
  constexpr Q16 kThreeHalves = Q16::from_raw(3 << 15);  // 1 / (2/3), exact in Q16
  for (int f = 0; f < kFingers; ++f) {
    const Q16 j3 = sat_add(mul<16>(model.base_a[f], s[f]), model.base_b[f]);
    const Q16 j1 = sat_add(mul<16>(model.base_c[f], j3), model.base_d[f]);
    out[f * kSlots + 0] = j3;
    out[f * kSlots + 1] = mul<16>(kThreeHalves, j1);
    out[f * kSlots + 2] = j1;
  }
}

}  // namespace glovebridge::core
