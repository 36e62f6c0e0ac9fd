#pragma once
// The earlier single-motion method (eqs. 1-3), kept as the baseline every
// improvement is measured against: joint 3 = a S + b (eq. 1; a and b absorb
// eq. 4, so S is used instead of the raw value), joint 1 = c joint 3 + d
// (eq. 2), joint 2 = joint 1 / (2/3) (eq. 3).
#include "glovebridge/core/joint_curves.hpp"

namespace glovebridge::core {

void baseline_angles(const Model& model, const Sensors& s, Angles& out);

}  // namespace glovebridge::core
