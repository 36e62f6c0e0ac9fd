#include "glovebridge/hal/pose_gestures.hpp"

#include <cmath>

namespace glovebridge::hal {

void store_gestures(const core::Gestures& g, Pose& pose) {
  for (int j = 0; j < kJoints; ++j)
    pose.joint_curl[static_cast<std::size_t>(j)] =
        static_cast<float>(core::to_double(g.joint_curl[static_cast<std::size_t>(j)]));
  std::uint8_t open = 0, closed = 0;
  for (int f = 0; f < core::kFingers; ++f) {
    if (g.finger[static_cast<std::size_t>(f)] == core::FingerState::open) open |= 1u << f;
    if (g.finger[static_cast<std::size_t>(f)] == core::FingerState::closed) closed |= 1u << f;
  }
  pose.fingers_open = open;
  pose.fingers_closed = closed;
  pose.gesture = g.number;
  pose.buttons = 0;
  if (g.buttons & core::kGestureGrab) pose.buttons |= kButtonGrab;
  if (g.buttons & core::kGesturePinch) pose.buttons |= kButtonPinch;
  if (g.buttons & core::kGestureTrigger) pose.buttons |= kButtonTrigger;
}

void derive_gestures(const core::GestureConfig& cfg, core::GestureState& state, Pose& pose) {
  core::JointAngles a{};
  for (int j = 0; j < kJoints; ++j) {
    // A pose's angle is a frame's data, not a setting to refuse: one Q16 cannot
    // hold (NaN, or beyond +-30000 degrees, no glove's) counts as the nearest
    // that it can, so the frame still yields its gestures.
    const double d = pose.angle_deg[static_cast<std::size_t>(j)];
    const double c = std::isnan(d) ? 0.0 : std::fmax(-30000.0, std::fmin(30000.0, d));
    core::from_double(c, a[static_cast<std::size_t>(j)]);  // always holds: |c| <= 30000
  }
  core::Gestures g;
  core::detect_gestures(cfg, a, state, g);
  store_gestures(g, pose);
}

void derive_gestures(Pose& pose) {
  static const core::GestureConfig cfg = core::default_gesture_config();
  core::GestureState fresh;
  derive_gestures(cfg, fresh, pose);
}

}  // namespace glovebridge::hal
