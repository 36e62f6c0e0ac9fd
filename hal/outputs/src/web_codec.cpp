#include "glovebridge/hal/outputs/web_codec.hpp"

#include <cstdio>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/number_text.hpp"

namespace glovebridge::hal::outputs {

void append_json_string(std::string& s, const std::string& v) {
  s += '"';
  for (const char c : v) {
    if (c == '"' || c == '\\') {
      s += '\\';
      s += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      s += buf;
    } else {
      s += c;
    }
  }
  s += '"';
}

std::string web_meta_json(const std::string& title, const std::vector<std::string>& motions) {
  std::string s = "{\"title\":";
  append_json_string(s, title);
  s += ",\"joints\":[";
  for (int j = 0; j < hal::kJoints; ++j) {
    if (j) s += ',';
    append_json_string(s, core::kJointNames[j]);
  }
  s += "],\"motions\":[";
  for (std::size_t m = 0; m < motions.size(); ++m) {
    if (m) s += ',';
    append_json_string(s, motions[m]);
  }
  s += "]}";
  return s;
}

std::string web_frame_json(const hal::Pose& p) {
  std::string s;
  s.reserve(256);
  s += "{\"seq\":" + std::to_string(p.seq) + ",\"hand\":\"" + core::hand_name(p.hand) + "\",\"t\":";
  hal::append_fixed(s, static_cast<double>(p.t_us) / 1e6, 4);
  s += ",\"a\":[";
  for (int j = 0; j < hal::kJoints; ++j) {
    if (j) s += ',';
    hal::append_fixed(s, p.angle_deg[j], 2);
  }
  s += "],\"r\":[";
  for (int m = 0; m < p.motion_count && m < hal::kMaxMotionsOut; ++m) {
    if (m) s += ',';
    hal::append_fixed(s, p.ratio[m], 4);
  }
  s += "],\"s\":" + std::to_string(p.status) + "}";
  return s;
}

}  // namespace glovebridge::hal::outputs
