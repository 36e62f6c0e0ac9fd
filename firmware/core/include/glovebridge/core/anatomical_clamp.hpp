#pragma once
// The natural method's last step: every joint held inside its anatomical
// range (the model's angle_min..angle_max, Q16 degrees), so no pose the hand
// cannot make reaches a sink. Inline: it runs fifteen times a frame inside
// the joint maps' loop (joint_map.cpp), where the MCU budget counts each call.
#include "glovebridge/core/fixed.hpp"
#include "glovebridge/core/model.hpp"

namespace glovebridge::core {

// `angle` of joint `j` held inside the model's range; true when it was outside.
inline bool clamp_anatomically(const Model& m, int j, Q16& angle) {
  const Q16 held = clamp(angle, m.angle_min[j], m.angle_max[j]);
  const bool moved = held != angle;
  angle = held;
  return moved;
}

}  // namespace glovebridge::core
