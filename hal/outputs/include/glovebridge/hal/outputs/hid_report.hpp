#pragma once
// The glovebridge HID interface: one report descriptor with two application
// collections, and a pure encoder/decoder for their input reports.
//
//   report 1 (vendor page 0xFF00, 51 bytes): 15 joint angles as int16
//            centidegrees, 8 mix ratios, motion count, status, sequence;
//   report 2 (Generic Desktop joystick, 13 bytes): 5 axes, one curl per finger,
//            and 13 gesture buttons (grab, pinch, trigger, fingers closed, open).
//
// docs/HID.md documents every byte; tests check this descriptor item by item.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/pose.hpp"
#include "glovebridge/hal/raw_frame.hpp"

namespace glovebridge::hal::outputs::hid {

// The right hand's ids (the only hand of a one-glove board). A left hand's
// reports are 3 (pose) and 4 (curls), with the same layout: the report id says
// the hand, on one-hand and two-hand boards alike.
inline constexpr std::uint8_t kPoseReportId = 1;
inline constexpr std::uint8_t kCurlReportId = 2;
inline constexpr std::uint8_t kLeftHandIdOffset = 2;
constexpr std::uint8_t pose_report_id(core::Hand h) {
  return h == core::Hand::left ? kPoseReportId + kLeftHandIdOffset : kPoseReportId;
}
constexpr std::uint8_t curl_report_id(core::Hand h) {
  return h == core::Hand::left ? kCurlReportId + kLeftHandIdOffset : kCurlReportId;
}
using core::HandMask;
using core::kBothHands;
using core::kLeftHand;
using core::kRightHand;
inline constexpr std::size_t kPoseReportSize = 51;  // including the report id byte
inline constexpr std::size_t kCurlReportSize = 13;
inline constexpr std::size_t kCurlButtonsAt = 11;  // uint16 LE, bits 0..12 = buttons 1..13
inline constexpr std::size_t kMaxReportSize = kPoseReportSize;  // configfs report_length

// Byte offsets inside report 1.
inline constexpr std::size_t kPoseAnglesAt = 1;        // 15 x int16 LE
inline constexpr std::size_t kPoseRatiosAt = 31;       // 8 x uint16 LE, 10000 = 1.0
inline constexpr std::size_t kPoseMotionCountAt = 47;  // uint8
inline constexpr std::size_t kPoseStatusAt = 48;       // uint8, hal::StatusBits
inline constexpr std::size_t kPoseSeqAt = 49;          // uint16 LE, low 16 bits of Pose::seq

// The report descriptor, byte for byte: the two collections of each hand in
// `hands` (right first), their report ids as above. kRightHand is the
// one-glove descriptor of every earlier version, unchanged.
std::span<const std::uint8_t> report_descriptor(HandMask hands = kRightHand);

// USB identity used for the gadget and looked for by `glovectl hid`.
inline constexpr std::uint16_t kDefaultVendorId = 0x1d6b;   // Linux Foundation
inline constexpr std::uint16_t kDefaultProductId = 0x0104;  // Multifunction Composite Gadget

using PoseReport = std::array<std::uint8_t, kPoseReportSize>;
using CurlReport = std::array<std::uint8_t, kCurlReportSize>;

// Report 2's buttons: bit 0 grab, 1 pinch, 2 trigger (OpenGloves), bits 3-7
// thumb..little closed, bits 8-12 thumb..little open (neither: in between).
std::uint16_t gesture_buttons(const Pose& pose);
// The 5DT number (0..15, -1 in between) that those buttons carry.
int five_dt_number(std::uint16_t buttons);

// Encoders. Values out of range are saturated and the encoded status then carries
// kStatusClamped (the pose itself is not changed).
PoseReport encode_pose_report(const Pose& pose);
CurlReport encode_curl_report(const Pose& pose);

struct DecodedPose {
  core::Hand hand = core::Hand::right;  // from the report id
  std::uint16_t seq = 0;
  std::uint8_t status = 0;
  std::uint8_t motion_count = 0;
  std::array<float, kJoints> angle_deg{};
  std::array<float, kMaxMotionsOut> ratio{};
};
struct DecodedCurl {
  core::Hand hand = core::Hand::right;
  std::array<std::uint16_t, kFingers> curl{};  // 0..4095, thumb..little
  std::uint16_t buttons = 0;                   // gesture_buttons()
};
struct DecodeError {
  std::size_t offset = 0;  // byte offset of the problem inside the report
  std::string what;
};
using Decoded = std::variant<DecodedPose, DecodedCurl, DecodeError>;

// Decodes one input report (first byte = report id). Never throws.
Decoded decode_report(std::span<const std::uint8_t> report);

// Compares a descriptor read from a device with report_descriptor(). Returns
// std::nullopt when equal, else where they first differ ("byte 12: device 0x26,
// expected 0x16", or a length difference).
std::optional<std::string> compare_descriptor(std::span<const std::uint8_t> got,
                                              HandMask hands = kRightHand);

// Length of the report with this id, or 0 for an unknown id (used to split a
// byte stream of concatenated reports, as the file stand-in writes them).
std::size_t report_size(std::uint8_t report_id);

}  // namespace glovebridge::hal::outputs::hid
