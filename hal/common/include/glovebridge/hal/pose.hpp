#pragma once
// What the estimator hands to every sink: 15 joint angles, the motion mix and
// status. Joint order is the one of the joint CSV format (../shared/data/README.md):
// thumb_cmc thumb_mcp thumb_ip, then mcp pip dip for index, middle, ring, little.
#include <array>
#include <cstdint>

#include "glovebridge/core/capacity.hpp"
#include "glovebridge/core/hand.hpp"

namespace glovebridge::hal {

inline constexpr int kJoints = core::kJoints;  // the core's hand (core/capacity.hpp)
// The sinks' wire formats carry this many ratios, whatever the core was built
// with; the core must not mix more.
inline constexpr int kMaxMotionsOut = 8;
static_assert(core::kMaxMotions <= kMaxMotionsOut, "the sinks carry 8 motion ratios at most");

// Bits of Pose::status.
enum StatusBits : std::uint8_t {
  kStatusSourceOk = 1u << 0,      // the glove is delivering frames
  kStatusCalibrating = 1u << 1,   // a calibration is in progress
  kStatusSourceLost = 1u << 2,    // the glove is gone; angles are the last good ones
  kStatusClamped = 1u << 3,       // some value was saturated or clamped this frame
  kStatusDefaultModel = 1u << 4,  // running the compiled-in default model
};

// Bits of Pose::buttons: OpenGloves' gestures (core/gestures.hpp).
enum ButtonBits : std::uint8_t {
  kButtonGrab = 1u << 0,
  kButtonPinch = 1u << 1,
  kButtonTrigger = 1u << 2,
};

struct Pose {
  std::uint32_t seq = 0;                      // frame counter, wraps
  std::uint64_t t_us = 0;                     // time of the raw frame this pose came from
  std::array<float, kJoints> angle_deg{};     // flexion positive
  std::array<float, kMaxMotionsOut> ratio{};  // mix ratios, sum to 1 over motion_count
  std::uint8_t motion_count = 0;
  std::uint8_t status = 0;
  // Gestures (core/gestures.hpp; pose_gestures.hpp fills them): each joint's
  // curl 0..1 from the user's open hand, fingers open / closed (bit f = finger
  // f, thumb bit 0; neither bit: in between), the 5DT number (-1 in between)
  // and OpenGloves' grab / pinch / trigger.
  std::array<float, kJoints> joint_curl{};
  std::uint8_t fingers_open = 0;
  std::uint8_t fingers_closed = 0;
  std::int8_t gesture = -1;
  std::uint8_t buttons = 0;  // ButtonBits
  // The glove this pose came from: sinks route by it (report ids, CAN base
  // ids, one OpenGloves port per hand) and JSON names it.
  core::Hand hand = core::Hand::right;
};

}  // namespace glovebridge::hal
