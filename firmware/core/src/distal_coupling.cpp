#include "glovebridge/core/distal_coupling.hpp"

namespace glovebridge::core {

void couple_distal(const Model& model, Angles& out) {
  for (int f = 0; f < kFingers; ++f) {
    const Q16 mid = out[f * kSlots + 1];
    out[f * kSlots + 2] = sat_add(mul<16>(model.dip_ratio[f], mid), model.dip_offset[f]);
  }
}

}  // namespace glovebridge::core
