#pragma once
// Step 3: joint angles from the mix. Per motion, finger and joint a cubic maps S
// to the angle (eqs. 6, 7); the mixed coefficients are the ratio-weighted sums
// (eq. 8); the distal joint then follows by eq. 3 (distal_coupling.hpp).
#include <array>

#include "glovebridge/core/model.hpp"
#include "glovebridge/core/motion_mix.hpp"
#include "glovebridge/core/normalise.hpp"

namespace glovebridge::core {

using Angles = std::array<Q16, kJoints>;

// Horner evaluation of one cubic at S (no range clamp). Saturates.
Q16 eval_cubic(const std::array<Q12, 4>& a, Q16 s);

// Eq. 8 as written: blend the coefficients, then evaluate (the paper's form).
// Used when the model does not clamp.
void blend_coefficients(const Model& model, const Ratios& r, const Sensors& s, Angles& out);

// The same by blending each motion's angle, each cubic evaluated with S held
// inside its own fitted range. Equal to blend_coefficients when nothing clamps
// (eq. 8 is linear). Returns true when some S was clamped.
bool blend_angles(const Model& model, const Ratios& r, const Sensors& s, Angles& out);

}  // namespace glovebridge::core
