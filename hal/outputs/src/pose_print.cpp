#include "glovebridge/hal/outputs/pose_print.hpp"

#include <cstdio>

namespace glovebridge::hal {
namespace {

void append(std::string& s, const char* fmt, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, fmt, v);
  s += buf;
}

constexpr const char* kFingerNames[kFingers] = {"thumb", "index", "middle", "ring", "little"};

}  // namespace

PrintablePose printable(const hid::DecodedPose& p) {
  PrintablePose o;
  o.seq = p.seq;
  o.status = p.status;
  o.motion_count = p.motion_count;
  o.angle_deg = p.angle_deg;
  o.ratio = p.ratio;
  o.source = "hid";
  return o;
}

PrintablePose printable(const can::DecodedPose& p) {
  PrintablePose o;
  o.seq = p.seq;
  o.status = p.status;
  o.motion_count = p.motion_count;
  o.angle_deg = p.angle_deg;
  o.ratio = p.ratio;
  o.curl = p.curl;
  o.source = p.fd ? "canfd" : "can";
  return o;
}

std::string status_names(std::uint8_t s) {
  static constexpr std::pair<std::uint8_t, const char*> kBits[] = {
      {kStatusSourceOk, "ok"},
      {kStatusCalibrating, "calibrating"},
      {kStatusSourceLost, "lost"},
      {kStatusClamped, "clamped"},
      {kStatusDefaultModel, "default-model"}};
  std::string out;
  for (const auto& [bit, name] : kBits) {
    if ((s & bit) == 0) continue;
    if (!out.empty()) out += ',';
    out += name;
  }
  return out;
}

std::string to_json_line(const PrintablePose& p) {
  std::string s = "{\"source\":\"" + p.source + "\",\"seq\":" + std::to_string(p.seq) +
                  ",\"status\":" + std::to_string(p.status) +
                  ",\"motion_count\":" + std::to_string(p.motion_count) + ",\"angles\":[";
  for (int j = 0; j < kJoints; ++j) {
    if (j) s += ',';
    append(s, "%.2f", static_cast<double>(p.angle_deg[static_cast<std::size_t>(j)]));
  }
  s += "],\"ratios\":[";
  for (int m = 0; m < p.motion_count && m < kMaxMotionsOut; ++m) {
    if (m) s += ',';
    append(s, "%.4f", static_cast<double>(p.ratio[static_cast<std::size_t>(m)]));
  }
  s += ']';
  if (p.curl) {
    s += ",\"curl\":[";
    for (int f = 0; f < kFingers; ++f) {
      if (f) s += ',';
      append(s, "%.4f", static_cast<double>((*p.curl)[static_cast<std::size_t>(f)]));
    }
    s += ']';
  }
  s += '}';
  return s;
}

std::string to_text_line(const PrintablePose& p) {
  std::string s = "seq " + std::to_string(p.seq) + " [" + status_names(p.status) + "] mix";
  for (int m = 0; m < p.motion_count && m < kMaxMotionsOut; ++m) {
    append(s, " %.2f", static_cast<double>(p.ratio[static_cast<std::size_t>(m)]));
  }
  for (int f = 0; f < kFingers; ++f) {
    s += " | ";
    s += kFingerNames[f];
    for (int j = 0; j < 3; ++j)
      append(s, " %6.1f", static_cast<double>(p.angle_deg[static_cast<std::size_t>(3 * f + j)]));
  }
  return s;
}

}  // namespace glovebridge::hal
