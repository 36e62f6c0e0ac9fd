#pragma once
// Eq. 3 of METHOD.md, per finger: the distal (DIP) joint follows the middle
// (PIP) one, DIP = ratio * PIP + offset, after the joint curves (the paper's
// methods and the baseline; the natural method maps every joint itself).
// ratio Q16 (the model's dip_ratio), offset Q16 degrees; saturates.
#include "glovebridge/core/joint_curves.hpp"
#include "glovebridge/core/model.hpp"

namespace glovebridge::core {

// Sets joint 2 of each finger from its joint 1 in `out`.
void couple_distal(const Model& model, Angles& out);

}  // namespace glovebridge::core
