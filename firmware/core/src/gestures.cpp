#include "glovebridge/core/gestures.hpp"

namespace glovebridge::core {
namespace {

constexpr std::int32_t kOne = 1 << 16;  // 1.0 in Q16

constexpr Q16 fraction(std::int32_t num, std::int32_t den) {
  return Q16::from_raw(static_cast<std::int32_t>((std::int64_t{num} << 16) / den));
}

// (a - open) / span clamped to 0..1, Q16, without a division: d is held in
// 0..span first, so d * inv_span stays within 2^16 * 2^30 * 2^16 < 2^63.
Q16 joint_curl(const GestureConfig& cfg, int j, Q16 a) {
  std::int64_t d = std::int64_t{a.raw} - cfg.open[j].raw;
  if (d < 0) d = 0;
  if (d > cfg.span[j].raw) d = cfg.span[j].raw;
  std::int64_t c = round_shift(d * cfg.inv_span[j].raw, 30);
  if (c > kOne) c = kOne;
  return Q16::from_raw(static_cast<std::int32_t>(c));
}

FingerState classify(FingerState s, bool primed, Q16 c, Q16 lo, Q16 hi, Q16 h) {
  const std::int32_t v = c.raw;
  if (!primed)
    return v <= lo.raw ? FingerState::open
                       : (v >= hi.raw ? FingerState::closed : FingerState::between);
  switch (s) {
    case FingerState::open:
      if (v >= hi.raw) return FingerState::closed;
      return v > lo.raw + h.raw ? FingerState::between : FingerState::open;
    case FingerState::closed:
      if (v <= lo.raw) return FingerState::open;
      return v < hi.raw - h.raw ? FingerState::between : FingerState::closed;
    case FingerState::between:
      break;
  }
  if (v <= lo.raw) return FingerState::open;
  return v >= hi.raw ? FingerState::closed : FingerState::between;
}

}  // namespace

GestureConfig make_gesture_config(const GestureThresholds& thresholds, const JointAngles& open,
                                  const JointAngles& full) {
  GestureConfig cfg{thresholds};
  for (int j = 0; j < kJoints; ++j) {
    cfg.open[j] = open[j];
    std::int64_t span = std::int64_t{full[j].raw} - open[j].raw;
    if (span < kOne) span = kOne;
    if (span > kRawMax) span = kRawMax;
    cfg.span[j] = Q16::from_raw(static_cast<std::int32_t>(span));
    // 2^46 / span: 1 / span degrees in Q30 (span in Q16), rounded.
    cfg.inv_span[j] =
        Fixed<30>::from_raw(static_cast<std::int32_t>(((std::int64_t{1} << 46) + span / 2) / span));
  }
  return cfg;
}

GestureConfig default_gesture_config() {
  JointAngles open{}, full{};
  for (int j = 0; j < kJoints; ++j) full[j] = Q16::from_int(kDefaultFullCurlDeg[j]);
  GestureThresholds t;
  for (int f = 0; f < kFingers; ++f) {
    t.open_below[f] = fraction(3, 10);
    t.closed_above[f] = fraction(7, 10);
  }
  t.hysteresis = fraction(1, 20);
  t.grab_at = t.pinch_at = t.trigger_at = fraction(1, 2);
  return make_gesture_config(t, open, full);
}

void detect_gestures(const GestureConfig& cfg, const JointAngles& angle, GestureState& state,
                     Gestures& out) {
  for (int j = 0; j < kJoints; ++j) out.joint_curl[j] = joint_curl(cfg, j, angle[j]);
  for (int f = 0; f < kFingers; ++f) {
    const std::int32_t sum =
        out.joint_curl[3 * f].raw + out.joint_curl[3 * f + 1].raw + out.joint_curl[3 * f + 2].raw;
    out.curl[f] = Q16::from_raw((sum + 1) / 3);  // nearest (sum >= 0)
    state.finger[f] = classify(state.finger[f], state.primed, out.curl[f], cfg.open_below[f],
                               cfg.closed_above[f], cfg.hysteresis);
    out.finger[f] = state.finger[f];
  }
  state.primed = true;

  std::int8_t number = 0;
  for (int f = 1; f < kFingers; ++f) {
    if (out.finger[f] == FingerState::between) {
      number = kNoGesture;
      break;
    }
    if (out.finger[f] == FingerState::open)
      number = static_cast<std::int8_t>(number | 1 << (f - 1));
  }
  out.number = number;

  // Compared as sums (4 x mean, 2 x mean) so nothing divides; strictly above,
  // as gesture.ino's `<= ANALOG_MAX/2 ? 0 : 1`.
  const std::int64_t fingers =
      std::int64_t{out.curl[1].raw} + out.curl[2].raw + out.curl[3].raw + out.curl[4].raw;
  const std::int64_t pinch = std::int64_t{out.curl[0].raw} + out.curl[1].raw;
  std::uint8_t b = 0;
  if (fingers > 4 * std::int64_t{cfg.grab_at.raw}) b |= kGestureGrab;
  if (pinch > 2 * std::int64_t{cfg.pinch_at.raw}) b |= kGesturePinch;
  if (out.curl[1].raw > cfg.trigger_at.raw) b |= kGestureTrigger;
  out.buttons = b;
}

}  // namespace glovebridge::core
