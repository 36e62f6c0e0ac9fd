#pragma once
// Runs the estimator on every check case and counts the outputs that differ
// from the host's, bit for bit. Shared by the bare-metal image and the
// hosted check program.
#include "mcu_model.hpp"

namespace glovebridge::mcu {

inline int count_mismatches(core::Estimator& estimator) {
  int bad = 0;
  for (const Case& c : kCases) {
    core::Output out{};
    estimator.step(c.counts, out);
    for (int j = 0; j < core::kJoints; ++j) bad += out.angle[j].raw != c.angle[j];
    for (int p = 0; p < out.motion_count; ++p) bad += out.ratio[p].raw != c.ratio[p];
    bad += out.flags != c.flags;
  }
  return bad;
}

}  // namespace glovebridge::mcu
