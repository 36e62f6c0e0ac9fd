#pragma once
// The OpenGloves driver's "alpha" encoding (LucidVR/opengloves-driver,
// server/src/communication/encoding/alpha/alpha_encoding_service.cpp; the
// info keys as in senseshift/opengloves-lib src/opengloves/alpha.hpp):
//   A..E          whole-finger curl, thumb..pinky, integer 0..4095
//   (XAA)..(XAD)  joint 0..3 curl of finger X in A..E, integer 0..4095
//   P             analog trigger value 0..4095 (we send the index curl)
//   I, L, M       trigger click, grab gesture, pinch gesture: present = on
//   (ZV)n(ZG)n(ZH)n  info reply to the driver's "Z": firmware version,
//                    device type (0 = LucidGloves), hand (0 left, 1 right)
// One newline-terminated ASCII line per message. docs/OPENGLOVES.md has the
// mapping from joint angles to these curls.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/number_text.hpp"
#include "glovebridge/hal/pose.hpp"
#include "glovebridge/hal/raw_frame.hpp"

namespace glovebridge::hal::outputs::opengloves {

inline constexpr int kMaxAnalog = 4095;  // the driver's default max_analog_value
inline constexpr int kFirmwareVersion = 1;
inline constexpr int kDeviceTypeLucidGloves = 0;
// The driver's hand numbers ((ZH) in the info reply): 0 left, 1 right.
using Hand = core::Hand;

// The four driver joints of each finger, from our three angles: OpenVR bones
// metacarpal, proximal, middle, distal (thumb: metacarpal, proximal, distal, tip).
std::array<std::array<std::uint16_t, 4>, kFingers> joint_values(const Pose& pose);
std::array<std::uint16_t, kFingers> finger_values(const Pose& pose);

struct LineFormat {
  bool joints = true;         // the (XAA)..(XAD) joint keys
  bool trigger_value = true;  // P: the analog trigger (index curl)
  bool buttons = true;        // I (trigger), L (grab), M (pinch) when on
};

// The longest line in this format, newline included, from the format itself:
// every value is a curl on 0..kMaxAnalog, so at most four digits; A..E five
// characters each ("A4095"), the twenty joint keys nine ("(AAA)4095"), P five,
// I L M one each, the newline one. All keys on: 214 (the widest pose, every
// curl 1 and every button on, makes exactly this: test_opengloves.cpp).
constexpr std::size_t max_line_length(const LineFormat& f) {
  static_assert(kMaxAnalog <= 9999, "four digits a value");
  return 5 * 5 + (f.joints ? 20 * 9 : 0) + (f.trigger_value ? 5 : 0) + (f.buttons ? 3 : 0) + 1;
}
inline constexpr std::size_t kLongestLine = max_line_length(LineFormat{});
// The room write_line needs at `out`: the longest line and the digit writer's
// room past its last number (hal::write_unsigned's contract).
inline constexpr std::size_t kLineRoom = kLongestLine + hal::kNumberRoom;

// "A..(AAA)..(AAB)..(AAC)..(AAD)..B..E..P..ILM\n" (the button keys only when
// on). A line whose every value would be 0 with no button on carries A1 (and
// (AAA)1): the driver refuses a packet equal to its empty one.
// Written at `out`, which has room for kLineRoom characters; returns the end.
// The sink's way: fixed storage, nothing allocated whatever the pose.
char* write_line(char* out, const Pose& pose, const LineFormat& format);
// The same as a new string; for tests and other callers.
std::string encode_line(const Pose& pose, const LineFormat& format);
// The same with `joints` as given and everything else on.
std::string encode_line(const Pose& pose, bool joints);

// The info reply, "(ZV)1(ZG)0(ZH)1\n": at most kInfoReplyRoom characters
// ("(ZV)", a sign and ten digits, "(ZG)0(ZH)1\n"), written at `out`, which
// has room for kInfoReplyRoom + hal::kNumberRoom characters; returns the end.
inline constexpr std::size_t kInfoReplyRoom = 4 + 11 + 5 + 5 + 1;
char* write_info_reply(char* out, Hand hand, int firmware_version = kFirmwareVersion);
std::string info_reply(Hand hand, int firmware_version = kFirmwareVersion);

// Parses one line into key -> value, the driver's way: a key is one capital
// letter or a parenthesised group; its value is the digits that follow (may be
// empty for button keys). Returns std::nullopt and sets `error` ("column N: ...")
// for a character that is neither.
std::optional<std::map<std::string, int>> parse_line(std::string_view line, std::string& error);

}  // namespace glovebridge::hal::outputs::opengloves
