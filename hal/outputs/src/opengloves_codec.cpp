#include "glovebridge/hal/outputs/opengloves_codec.hpp"

#include <charconv>

#include "glovebridge/hal/number_text.hpp"
#include "glovebridge/hal/outputs/finger_curl.hpp"

namespace glovebridge::hal::outputs::opengloves {

std::array<std::array<std::uint16_t, 4>, kFingers> joint_values(const Pose& pose) {
  std::array<std::array<std::uint16_t, 4>, kFingers> out{};
  for (int f = 0; f < kFingers; ++f) {
    const std::uint16_t a = curl_to_int(joint_curl(pose, 3 * f + 0), kMaxAnalog);
    const std::uint16_t b = curl_to_int(joint_curl(pose, 3 * f + 1), kMaxAnalog);
    const std::uint16_t c = curl_to_int(joint_curl(pose, 3 * f + 2), kMaxAnalog);
    auto& j = out[static_cast<std::size_t>(f)];
    if (f == 0) {
      // Thumb: bones metacarpal (CMC), proximal (MCP), distal (IP), tip (follows IP).
      j = {a, b, c, c};
    } else {
      // Finger: the metacarpal bone has no joint of ours; it follows the MCP,
      // then proximal (MCP), middle (PIP), distal (DIP).
      j = {a, a, b, c};
    }
  }
  return out;
}

std::array<std::uint16_t, kFingers> finger_values(const Pose& pose) {
  std::array<std::uint16_t, kFingers> out{};
  for (int f = 0; f < kFingers; ++f) {
    out[static_cast<std::size_t>(f)] = curl_to_int(finger_curl(pose, f), kMaxAnalog);
  }
  return out;
}

char* write_line(char* p, const Pose& pose, const LineFormat& format) {
  const bool joints = format.joints;
  auto whole = finger_values(pose);
  auto parts = joint_values(pose);
  const std::uint16_t trigger = whole[1];
  const bool any_button = format.buttons && pose.buttons != 0;
  bool all_zero = !any_button && (!format.trigger_value || trigger == 0);
  for (int f = 0; f < kFingers; ++f) {
    all_zero = all_zero && whole[static_cast<std::size_t>(f)] == 0;
    if (joints)
      for (const auto v : parts[static_cast<std::size_t>(f)]) all_zero = all_zero && v == 0;
  }
  if (all_zero) {
    // The driver compares the decoded packet with an empty one and drops it
    // if equal ("Peripheral packet was empty."); 1/4095 of thumb curl is not
    // visible in the hand.
    whole[0] = 1;
    parts[0][0] = 1;
  }
  // Written in place (a push_back per character was most of the sink's cost);
  // max_line_length bounds it.
  // <= 65535; hal's digit writer (four digits per step) rather than
  // std::to_chars: 25 numbers a line, a third of the sink's cost.
  const auto put_int = [&p](unsigned v) { p = hal::write_unsigned(p, v); };
  for (int f = 0; f < kFingers; ++f) {
    const char key = static_cast<char>('A' + f);
    *p++ = key;
    put_int(whole[static_cast<std::size_t>(f)]);
    if (!joints) continue;
    for (int j = 0; j < 4; ++j) {
      *p++ = '(';
      *p++ = key;
      *p++ = 'A';
      *p++ = static_cast<char>('A' + j);
      *p++ = ')';
      put_int(parts[static_cast<std::size_t>(f)][static_cast<std::size_t>(j)]);
    }
  }
  if (format.trigger_value) {
    *p++ = 'P';
    put_int(trigger);
  }
  if (format.buttons) {
    if (pose.buttons & kButtonTrigger) *p++ = 'I';
    if (pose.buttons & kButtonGrab) *p++ = 'L';
    if (pose.buttons & kButtonPinch) *p++ = 'M';
  }
  *p++ = '\n';
  return p;
}

std::string encode_line(const Pose& pose, const LineFormat& format) {
  char buf[kLineRoom];
  return std::string(buf, write_line(buf, pose, format));
}

std::string encode_line(const Pose& pose, bool joints) {
  LineFormat f;
  f.joints = joints;
  return encode_line(pose, f);
}

char* write_info_reply(char* p, Hand hand, int firmware_version) {
  const auto put = [&p](const char* text) {
    while (*text) *p++ = *text++;
  };
  put("(ZV)");
  auto version = static_cast<unsigned>(firmware_version);
  if (firmware_version < 0) {
    *p++ = '-';
    version = 0u - version;  // the magnitude, INT_MIN's included
  }
  p = hal::write_unsigned(p, version);
  put("(ZG)");
  p = hal::write_unsigned(p, static_cast<unsigned>(kDeviceTypeLucidGloves));
  put(hand == Hand::left ? "(ZH)0\n" : "(ZH)1\n");
  return p;
}

std::string info_reply(Hand hand, int firmware_version) {
  char buf[kInfoReplyRoom + hal::kNumberRoom];
  return std::string(buf, write_info_reply(buf, hand, firmware_version));
}

std::optional<std::map<std::string, int>> parse_line(std::string_view line, std::string& error) {
  std::map<std::string, int> out;
  std::size_t i = 0;
  auto is_key = [](char c) { return c >= 'A' && c <= 'Z'; };
  while (i < line.size()) {
    const char c = line[i];
    if (c == '\n' || c == '\r') {
      ++i;
      continue;
    }
    std::string key;
    if (c == '(') {
      const std::size_t start = i;
      ++i;
      while (i < line.size() && is_key(line[i])) ++i;
      if (i >= line.size() || line[i] != ')' || i == start + 1) {
        error = "column " + std::to_string(start + 1) + ": unterminated or empty (KEY)";
        return std::nullopt;
      }
      ++i;
      key = std::string(line.substr(start, i - start));
    } else if (is_key(c)) {
      key = std::string(1, c);
      ++i;
    } else {
      error =
          "column " + std::to_string(i + 1) + ": unexpected character '" + std::string(1, c) + "'";
      return std::nullopt;
    }
    int value = -1;  // a key with no digits (a button) reads as -1
    if (i < line.size() && line[i] >= '0' && line[i] <= '9') {
      value = 0;
      while (i < line.size() && line[i] >= '0' && line[i] <= '9') {
        if (value > 100000000) {
          error = "column " + std::to_string(i + 1) + ": value too long";
          return std::nullopt;
        }
        value = value * 10 + (line[i] - '0');
        ++i;
      }
    }
    out[key] = value;
  }
  return out;
}

}  // namespace glovebridge::hal::outputs::opengloves
