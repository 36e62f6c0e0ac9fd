#pragma once
// Gestures from the estimated angles: each joint's curl measured from the
// user's open hand, each finger open / in between / closed with hysteresis,
// the 5DT SDK's 16 open/closed gestures, and OpenGloves' grab, pinch and
// trigger. Run after Estimator::step on its angles; not part of the step, so a
// build that does not call it (the microcontroller image) carries none of it.
// No heap, no division on the frame path (detect_gestures); make_gesture_config
// divides once per model, on the host.
//
// Formats: angles and spans Q16 degrees; inv_span Q30 per degree (span >= 1
// degree, so inv_span <= 1.0); curls and thresholds Q16 fractions, 0..1
// (raw 0..65536).
#include <array>
#include <cstdint>

#include "glovebridge/core/capacity.hpp"
#include "glovebridge/core/fixed.hpp"

namespace glovebridge::core {

using JointAngles = std::array<Q16, kJoints>;

enum class FingerState : std::uint8_t { closed = 0, between = 1, open = 2 };

// Bits of Gestures::buttons (OpenGloves' keys in docs/OPENGLOVES.md).
enum GestureButtons : std::uint8_t {
  kGestureGrab = 1u << 0,
  kGesturePinch = 1u << 1,
  kGestureTrigger = 1u << 2,
};

// The 5DT number when some finger is in between.
inline constexpr std::int8_t kNoGesture = -1;

// What a finger's curl and the hand's mean curls are compared with.
struct GestureThresholds {
  // A finger is open at or below open_below, closed at or above closed_above;
  // it leaves either state only once its curl is `hysteresis` past the
  // threshold (docs/GESTURES.md).
  std::array<Q16, kFingers> open_below{};
  std::array<Q16, kFingers> closed_above{};
  Q16 hysteresis{};
  // OpenGloves (LucidGloves firmware gesture.ino): grab when the mean curl of
  // index..little is above grab_at, pinch when the mean of thumb and index is
  // above pinch_at, trigger when the index is above trigger_at (all 0.5 there).
  Q16 grab_at{}, pinch_at{}, trigger_at{};
};

// The thresholds and the hand the curls are measured on.
struct GestureConfig : GestureThresholds {
  JointAngles open{};                         // the user's open hand, degrees: curl 0
  JointAngles span{};                         // full curl minus open, degrees, >= 1
  std::array<Fixed<30>, kJoints> inv_span{};  // 1 / span
};

struct GestureState {
  std::array<FingerState, kFingers> finger{};
  bool primed = false;  // false: the next frame classifies without hysteresis
};

struct Gestures {
  std::array<Q16, kJoints> joint_curl{};  // 0..1 from the open hand
  std::array<Q16, kFingers> curl{};       // the mean of the finger's three joint curls
  std::array<FingerState, kFingers> finger{};
  // 5DT: bit 0 index .. bit 3 little, 1 = open (0 fist, 15 flat hand); the
  // thumb is ignored; kNoGesture while any of the four is in between.
  std::int8_t number = kNoGesture;
  std::uint8_t buttons = 0;  // GestureButtons
};

// Full curl per joint when a model gives none (thumb CMC MCP IP, then MCP PIP
// DIP for each finger; docs/OPENGLOVES.md gives the reasoning), degrees.
inline constexpr std::array<std::int32_t, kJoints> kDefaultFullCurlDeg = {
    120, 50, 70, 90, 100, 70, 90, 100, 70, 90, 100, 70, 90, 100, 70};

// The thresholds as given, measured on the hand from open (the open hand's
// angles) to full (the angles of a full curl, each at least 1 degree past
// open, or it is taken as open + 1). Divides: call once per model, not per
// frame.
GestureConfig make_gesture_config(const GestureThresholds& thresholds, const JointAngles& open,
                                  const JointAngles& full);
// The defaults: curls from 0 degrees to kDefaultFullCurlDeg, open below 0.3,
// closed above 0.7, hysteresis 0.05, OpenGloves' 0.5.
GestureConfig default_gesture_config();

void detect_gestures(const GestureConfig& cfg, const JointAngles& angle, GestureState& state,
                     Gestures& out);

}  // namespace glovebridge::core
