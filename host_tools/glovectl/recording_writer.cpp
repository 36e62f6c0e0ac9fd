#include "recording_writer.hpp"

#include <cstdio>

#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::glovectl {
namespace {

void append(std::string& s, const char* fmt, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, fmt, v);
  s += buf;
}

// Bone offsets (cm) from the parent joint, in a right hand's frame: fingers
// along +Y, the thumb out along -X. Lengths as in the web view (web/page/hand.js).
struct Chain {
  const char* name;
  double base_x, base_y;
  double len[3];
};
constexpr Chain kChains[5] = {
    {"thumb", -3.4, -2.8, {3.8, 3.0, 2.4}},  {"index", -2.7, 4.25, {4.2, 2.6, 2.0}},
    {"middle", -0.9, 4.25, {4.6, 2.9, 2.1}}, {"ring", 0.9, 4.25, {4.3, 2.7, 2.0}},
    {"little", 2.6, 4.25, {3.5, 2.1, 1.9}},
};

}  // namespace

std::string joint_csv_text(const std::vector<RecordedFrame>& frames, const std::string& motion) {
  std::string s = "t";
  for (int j = 0; j < hal::kJoints; ++j) s += std::string(",") + model::kJointNames[j];
  s += ",trial,motion\n";
  for (const auto& f : frames) {
    append(s, "%.6f", f.t);
    for (int j = 0; j < hal::kJoints; ++j) append(s, ",%.4f", f.angle_deg[j]);
    s += ",1," + motion + "\n";
  }
  return s;
}

std::string bvh_text(const std::vector<RecordedFrame>& frames, double rate_hz) {
  std::string s =
      "HIERARCHY\nROOT hand\n{\n  OFFSET 0.0 0.0 0.0\n"
      "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (int c = 0; c < 5; ++c) {
    const Chain& ch = kChains[c];
    std::string indent = "  ";
    for (int k = 0; k < 3; ++k) {
      s += indent + "JOINT " + model::kJointNames[c * 3 + k] + "\n" + indent + "{\n";
      const double x = k == 0 ? ch.base_x : 0.0;
      const double y = k == 0 ? ch.base_y : ch.len[k - 1];
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s  OFFSET %.4f %.4f 0.0\n", indent.c_str(), x, y);
      s += buf;
      s += indent + "  CHANNELS 3 Zrotation Xrotation Yrotation\n";
      indent += "  ";
    }
    char buf[96];
    std::snprintf(buf, sizeof buf, "%sEnd Site\n%s{\n%s  OFFSET 0.0 %.4f 0.0\n%s}\n",
                  indent.c_str(), indent.c_str(), indent.c_str(), ch.len[2], indent.c_str());
    s += buf;
    for (int k = 2; k >= 0; --k) {
      indent.resize(indent.size() - 2);
      s += indent + "}\n";
    }
  }
  s += "}\nMOTION\nFrames: " + std::to_string(frames.size()) + "\n";
  append(s, "Frame Time: %.9f\n", rate_hz > 0 ? 1.0 / rate_hz : 1.0 / 75.0);
  for (const auto& f : frames) {
    s += "0.0 0.0 0.0 0.0 0.0 0.0";
    // Flexion about each joint's own X axis; BVH angles are degrees.
    for (int j = 0; j < hal::kJoints; ++j) append(s, " 0.0 %.4f 0.0", f.angle_deg[j]);
    s += "\n";
  }
  return s;
}

}  // namespace glovebridge::glovectl
