#include "pose_print.hpp"

#include <CLI/CLI.hpp>
#include <utility>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/number_text.hpp"

namespace glovebridge::glovectl {

namespace {

// The fields every decoder gives.
template <typename Decoded>
PrintablePose common_fields(const Decoded& p, std::string source) {
  PrintablePose o;
  o.seq = p.seq;
  o.status = p.status;
  o.motion_count = p.motion_count;
  o.angle_deg = p.angle_deg;
  o.ratio = p.ratio;
  o.source = std::move(source);
  o.hand = p.hand;
  return o;
}

}  // namespace

PrintablePose printable(const hal::outputs::hid::DecodedPose& p) { return common_fields(p, "hid"); }

PrintablePose printable(const hal::outputs::can::DecodedPose& p) {
  PrintablePose o = common_fields(p, p.fd ? "canfd" : "can");
  o.curl = p.curl;
  return o;
}

std::string status_names(std::uint8_t s) {
  static constexpr std::pair<std::uint8_t, const char*> kBits[] = {
      {hal::kStatusSourceOk, "ok"},
      {hal::kStatusCalibrating, "calibrating"},
      {hal::kStatusSourceLost, "lost"},
      {hal::kStatusClamped, "clamped"},
      {hal::kStatusDefaultModel, "default-model"}};
  std::string out;
  for (const auto& [bit, name] : kBits) {
    if ((s & bit) == 0) continue;
    if (!out.empty()) out += ',';
    out += name;
  }
  return out;
}

std::string to_json_line(const PrintablePose& p) {
  std::string s = "{\"source\":\"" + p.source + "\",\"hand\":\"" + core::hand_name(p.hand) +
                  "\",\"seq\":" + std::to_string(p.seq) +
                  ",\"status\":" + std::to_string(p.status) +
                  ",\"motion_count\":" + std::to_string(p.motion_count) + ",\"angles\":[";
  for (int j = 0; j < kJoints; ++j) {
    if (j) s += ',';
    hal::append_fixed(s, static_cast<double>(p.angle_deg[static_cast<std::size_t>(j)]), 2);
  }
  s += "],\"ratios\":[";
  for (int m = 0; m < p.motion_count && m < kMaxMotionsOut; ++m) {
    if (m) s += ',';
    hal::append_fixed(s, static_cast<double>(p.ratio[static_cast<std::size_t>(m)]), 4);
  }
  s += ']';
  if (p.curl) {
    s += ",\"curl\":[";
    for (int f = 0; f < kFingers; ++f) {
      if (f) s += ',';
      hal::append_fixed(s, static_cast<double>((*p.curl)[static_cast<std::size_t>(f)]), 4);
    }
    s += ']';
  }
  s += '}';
  return s;
}

std::string to_text_line(const PrintablePose& p) {
  // A left hand's poses say so (two gloves); the right hand's lines are as ever.
  std::string s = std::string(p.hand == core::Hand::left ? "left hand " : "") + "seq " +
                  std::to_string(p.seq) + " [" + status_names(p.status) + "] mix";
  for (int m = 0; m < p.motion_count && m < kMaxMotionsOut; ++m) {
    s += ' ';
    hal::append_fixed(s, static_cast<double>(p.ratio[static_cast<std::size_t>(m)]), 2);
  }
  for (int f = 0; f < kFingers; ++f) {
    s += " | ";
    s += core::kFingerNames[static_cast<std::size_t>(f)];
    for (int j = 0; j < 3; ++j) {
      s += ' ';
      hal::append_fixed(s, static_cast<double>(p.angle_deg[static_cast<std::size_t>(3 * f + j)]), 1,
                        6);
    }
  }
  return s;
}

void add_print_options(CLI::App* cmd, PrintOptions& o, const std::string& timeout_help) {
  cmd->add_flag("--json", o.json, "one JSON object per line");
  cmd->add_option("--count", o.count, "stop after this many poses")->check(CLI::NonNegativeNumber);
  cmd->add_option("--timeout-ms", o.timeout_ms, timeout_help)->check(CLI::PositiveNumber);
}

}  // namespace glovebridge::glovectl
