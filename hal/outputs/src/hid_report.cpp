#include "glovebridge/hal/outputs/hid_report.hpp"

#include <cstdio>

#include "glovebridge/hal/outputs/finger_curl.hpp"
#include "glovebridge/hal/outputs/wire_units.hpp"

namespace glovebridge::hal::outputs::hid {
namespace {

// Item prefixes are (tag << 4) | (type << 2) | size; see HID 1.11 section 6.2.2.
// Every global item a collection relies on is set again inside it, so that
// neither collection inherits units or ranges from the other.
constexpr std::uint8_t kDescriptor[] = {
    // ---- Report 1: vendor-defined glove pose ----
    0x06, 0x00, 0xFF,              // Usage Page (Vendor Defined 0xFF00)
    0x09, 0x01,                    // Usage (0x01, glove pose)
    0xA1, 0x01,                    // Collection (Application)
    0x85, 0x01,                    //   Report ID (1)
    0x19, 0x10,                    //   Usage Minimum (0x10, thumb_cmc)
    0x29, 0x1E,                    //   Usage Maximum (0x1E, little_dip)
    0x16, 0xB0, 0xB9,              //   Logical Minimum (-18000)
    0x26, 0x50, 0x46,              //   Logical Maximum (18000)
    0x36, 0xB0, 0xB9,              //   Physical Minimum (-18000)
    0x46, 0x50, 0x46,              //   Physical Maximum (18000)
    0x65, 0x14,                    //   Unit (English Rotation: degrees)
    0x55, 0x0E,                    //   Unit Exponent (-2)
    0x75, 0x10,                    //   Report Size (16)
    0x95, 0x0F,                    //   Report Count (15)
    0x81, 0x02,                    //   Input (Data, Variable, Absolute)
    0x19, 0x20,                    //   Usage Minimum (0x20, ratio of motion 0)
    0x29, 0x27,                    //   Usage Maximum (0x27, ratio of motion 7)
    0x15, 0x00,                    //   Logical Minimum (0)
    0x26, 0x10, 0x27,              //   Logical Maximum (10000)
    0x35, 0x00,                    //   Physical Minimum (0)
    0x46, 0x10, 0x27,              //   Physical Maximum (10000)
    0x65, 0x00,                    //   Unit (None)
    0x55, 0x0C,                    //   Unit Exponent (-4)
    0x75, 0x10,                    //   Report Size (16)
    0x95, 0x08,                    //   Report Count (8)
    0x81, 0x02,                    //   Input (Data, Variable, Absolute)
    0x09, 0x28,                    //   Usage (0x28, motion count)
    0x15, 0x00,                    //   Logical Minimum (0)
    0x25, 0x08,                    //   Logical Maximum (8)
    0x35, 0x00,                    //   Physical Minimum (0)
    0x45, 0x00,                    //   Physical Maximum (0: same as logical)
    0x55, 0x00,                    //   Unit Exponent (0)
    0x75, 0x08,                    //   Report Size (8)
    0x95, 0x01,                    //   Report Count (1)
    0x81, 0x02,                    //   Input (Data, Variable, Absolute)
    0x09, 0x29,                    //   Usage (0x29, status bits)
    0x26, 0xFF, 0x00,              //   Logical Maximum (255)
    0x81, 0x02,                    //   Input (Data, Variable, Absolute)
    0x09, 0x2A,                    //   Usage (0x2A, sequence counter)
    0x27, 0xFF, 0xFF, 0x00, 0x00,  // Logical Maximum (65535)
    0x75, 0x10,                    //   Report Size (16)
    0x81, 0x02,                    //   Input (Data, Variable, Absolute)
    0xC0,                          // End Collection
    // ---- Report 2: Generic Desktop joystick, one curl per finger ----
    0x05, 0x01,        // Usage Page (Generic Desktop)
    0x09, 0x04,        // Usage (Joystick)
    0xA1, 0x01,        // Collection (Application)
    0x85, 0x02,        //   Report ID (2)
    0x09, 0x30,        //   Usage (X: thumb curl)
    0x09, 0x31,        //   Usage (Y: index curl)
    0x09, 0x32,        //   Usage (Z: middle curl)
    0x09, 0x33,        //   Usage (Rx: ring curl)
    0x09, 0x34,        //   Usage (Ry: little curl)
    0x15, 0x00,        //   Logical Minimum (0)
    0x26, 0xFF, 0x0F,  //   Logical Maximum (4095)
    0x35, 0x00,        //   Physical Minimum (0)
    0x45, 0x00,        //   Physical Maximum (0: same as logical)
    0x65, 0x00,        //   Unit (None)
    0x55, 0x00,        //   Unit Exponent (0)
    0x75, 0x10,        //   Report Size (16)
    0x95, 0x05,        //   Report Count (5)
    0x81, 0x02,        //   Input (Data, Variable, Absolute)
    0x05, 0x09,        //   Usage Page (Button): gestures, docs/HID.md
    0x19, 0x01,        //   Usage Minimum (button 1: grab)
    0x29, 0x0D,        //   Usage Maximum (button 13: little open)
    0x15, 0x00,        //   Logical Minimum (0)
    0x25, 0x01,        //   Logical Maximum (1)
    0x75, 0x01,        //   Report Size (1)
    0x95, 0x0D,        //   Report Count (13)
    0x81, 0x02,        //   Input (Data, Variable, Absolute)
    0x95, 0x03,        //   Report Count (3)
    0x81, 0x03,        //   Input (Constant): padding to 16 bits
    0xC0,              // End Collection
};

constexpr std::size_t kOneHand = sizeof kDescriptor;

// One hand's collections with that hand's report ids: the template item by
// item (a short item's prefix says its data size: 0, 1, 2 or 4 bytes), each
// Report ID item (0x85 NN) moved by the left hand's offset, so a data byte
// that happens to be 0x85 is never taken for one.
void put_hand(std::uint8_t* out, core::Hand hand) {
  for (std::size_t i = 0; i < kOneHand; ++i) out[i] = kDescriptor[i];
  if (hand == core::Hand::right) return;
  for (std::size_t i = 0; i < kOneHand;) {
    const std::size_t size = (kDescriptor[i] & 3u) == 3u ? 4 : kDescriptor[i] & 3u;
    if (kDescriptor[i] == 0x85)
      out[i + 1] = static_cast<std::uint8_t>(out[i + 1] + kLeftHandIdOffset);
    i += 1 + size;
  }
}

struct Descriptors {
  std::uint8_t left[kOneHand];
  std::uint8_t both[2 * kOneHand];
  Descriptors() {
    put_hand(left, core::Hand::left);
    put_hand(both, core::Hand::right);
    put_hand(both + kOneHand, core::Hand::left);
  }
};

}  // namespace

std::span<const std::uint8_t> report_descriptor(HandMask hands) {
  static const Descriptors d;
  if (hands == kBothHands) return d.both;
  if (hands == kLeftHand) return d.left;
  return kDescriptor;
}

std::optional<std::string> compare_descriptor(std::span<const std::uint8_t> got, HandMask hands) {
  const auto want = report_descriptor(hands);
  const std::size_t n = got.size() < want.size() ? got.size() : want.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (got[i] != want[i]) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "byte %zu: device 0x%02X, expected 0x%02X", i, got[i],
                    want[i]);
      return std::string(buf);
    }
  }
  if (got.size() != want.size()) {
    return "length: device " + std::to_string(got.size()) + " bytes, expected " +
           std::to_string(want.size());
  }
  return std::nullopt;
}

std::size_t report_size(std::uint8_t report_id) {
  switch (report_id) {
    case kPoseReportId:
    case kPoseReportId + kLeftHandIdOffset:
      return kPoseReportSize;
    case kCurlReportId:
    case kCurlReportId + kLeftHandIdOffset:
      return kCurlReportSize;
    default:
      return 0;
  }
}

std::uint16_t gesture_buttons(const Pose& pose) {
  std::uint16_t b = pose.buttons & 0x7u;  // buttons 1-3: grab, pinch, trigger
  b = static_cast<std::uint16_t>(b | (pose.fingers_closed & 0x1fu) << 3);  // 4-8
  b = static_cast<std::uint16_t>(b | (pose.fingers_open & 0x1fu) << 8);    // 9-13
  return b;
}

int five_dt_number(std::uint16_t buttons) {
  int n = 0;
  for (int f = 1; f < kFingers; ++f) {
    const unsigned closed = (buttons >> (3 + f)) & 1u;
    const unsigned open = (buttons >> (8 + f)) & 1u;
    if (closed == open) return -1;  // in between (or both, which no encoder sends)
    if (open != 0) n |= 1 << (f - 1);
  }
  return n;
}

PoseReport encode_pose_report(const Pose& pose) {
  PoseReport r{};
  bool clamped = false;
  r[0] = pose_report_id(pose.hand);
  for (int j = 0; j < kJoints; ++j) {
    const auto cd = wire::to_centideg(pose.angle_deg[static_cast<std::size_t>(j)], clamped);
    wire::put_le16(r, kPoseAnglesAt + 2 * static_cast<std::size_t>(j),
                   static_cast<std::uint16_t>(cd));
  }
  const int count = pose.motion_count > kMaxMotionsOut ? kMaxMotionsOut : pose.motion_count;
  for (int m = 0; m < kMaxMotionsOut; ++m) {
    // Ratios past motion_count are not meaningful: send them as 0.
    const float v = m < count ? pose.ratio[static_cast<std::size_t>(m)] : 0.0f;
    const int q = wire::saturate_round(v * wire::kRatioScale, 0, wire::kRatioScale, clamped);
    wire::put_le16(r, kPoseRatiosAt + 2 * static_cast<std::size_t>(m),
                   static_cast<std::uint16_t>(q));
  }
  if (pose.motion_count > kMaxMotionsOut) clamped = true;
  r[kPoseMotionCountAt] = static_cast<std::uint8_t>(count);
  r[kPoseStatusAt] = static_cast<std::uint8_t>(pose.status | (clamped ? kStatusClamped : 0));
  wire::put_le16(r, kPoseSeqAt, static_cast<std::uint16_t>(pose.seq & 0xffffu));
  return r;
}

CurlReport encode_curl_report(const Pose& pose) {
  CurlReport r{};
  r[0] = curl_report_id(pose.hand);
  for (int f = 0; f < kFingers; ++f) {
    wire::put_le16(r, 1 + 2 * static_cast<std::size_t>(f), curl_to_int(finger_curl(pose, f)));
  }
  wire::put_le16(r, kCurlButtonsAt, gesture_buttons(pose));
  return r;
}

Decoded decode_report(std::span<const std::uint8_t> report) {
  if (report.empty()) return DecodeError{0, "empty report"};
  const std::size_t want = report_size(report[0]);
  if (want == 0) return DecodeError{0, "unknown report id " + std::to_string(report[0])};
  if (report.size() != want) {
    return DecodeError{report.size() < want ? report.size() : want,
                       "report " + std::to_string(report[0]) + " has " +
                           std::to_string(report.size()) + " bytes, expected " +
                           std::to_string(want)};
  }
  const core::Hand hand = report[0] > kCurlReportId ? core::Hand::left : core::Hand::right;
  if (report[0] == curl_report_id(hand)) {
    DecodedCurl c;
    c.hand = hand;
    for (int f = 0; f < kFingers; ++f) {
      const std::size_t at = 1 + 2 * static_cast<std::size_t>(f);
      const std::uint16_t v = wire::get_le16(report, at);
      if (v > kMaxCount)
        return DecodeError{at, "curl " + std::to_string(v) + " above " + std::to_string(kMaxCount)};
      c.curl[static_cast<std::size_t>(f)] = v;
    }
    c.buttons = wire::get_le16(report, kCurlButtonsAt);
    if (c.buttons >> 13)
      return DecodeError{kCurlButtonsAt + 1, "padding bits of the buttons are not 0"};
    return c;
  }
  DecodedPose p;
  p.hand = hand;
  for (int j = 0; j < kJoints; ++j) {
    const std::size_t at = kPoseAnglesAt + 2 * static_cast<std::size_t>(j);
    const auto cd = static_cast<std::int16_t>(wire::get_le16(report, at));
    if (cd < -wire::kCentidegMax || cd > wire::kCentidegMax) {
      return DecodeError{at, "angle " + std::to_string(cd) + " outside +-18000 centidegrees"};
    }
    p.angle_deg[static_cast<std::size_t>(j)] = wire::from_centideg(cd);
  }
  for (int m = 0; m < kMaxMotionsOut; ++m) {
    const std::size_t at = kPoseRatiosAt + 2 * static_cast<std::size_t>(m);
    const std::uint16_t q = wire::get_le16(report, at);
    if (q > wire::kRatioScale)
      return DecodeError{at, "ratio " + std::to_string(q) + " above 10000"};
    p.ratio[static_cast<std::size_t>(m)] = static_cast<float>(q) / wire::kRatioScale;
  }
  p.motion_count = report[kPoseMotionCountAt];
  if (p.motion_count > kMaxMotionsOut) {
    return DecodeError{kPoseMotionCountAt,
                       "motion count " + std::to_string(p.motion_count) + " above 8"};
  }
  p.status = report[kPoseStatusAt];
  p.seq = wire::get_le16(report, kPoseSeqAt);
  return p;
}

}  // namespace glovebridge::hal::outputs::hid
