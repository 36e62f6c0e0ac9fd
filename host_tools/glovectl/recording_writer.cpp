#include "recording_writer.hpp"

#include "glovebridge/hal/number_text.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::glovectl {
namespace {

// Bone offsets (cm) from the parent joint, in a right hand's frame: fingers
// along +Y, flexion a positive turn about X (so the fingers curl towards +Z,
// the palm), hence the thumb out along +X, on the index's side. (Before, the
// thumb was at -X: with the palm at +Z that is a left hand; the web view's
// check against this export found it, web/test/hand.test.mjs.) Adult segment
// lengths. One chain a finger, in model::kFingerNames' order (thumb first).
struct Chain {
  double base_x, base_y;
  double len[model::kSlots];
};
constexpr Chain kChains[model::kFingers] = {
    {3.4, -2.8, {3.8, 3.0, 2.4}},  {2.7, 4.25, {4.2, 2.6, 2.0}},  {0.9, 4.25, {4.6, 2.9, 2.1}},
    {-0.9, 4.25, {4.3, 2.7, 2.0}}, {-2.6, 4.25, {3.5, 2.1, 1.9}},
};

}  // namespace

std::string joint_csv_text(const std::vector<RecordedFrame>& frames, const std::string& motion) {
  std::string s = "t";
  for (int j = 0; j < hal::kJoints; ++j) s += std::string(",") + model::kJointNames[j];
  s += ",trial,motion\n";
  for (const auto& f : frames) {
    hal::append_fixed(s, f.t, 6);
    for (int j = 0; j < hal::kJoints; ++j) {
      s += ',';
      hal::append_fixed(s, f.angle_deg[j], 4);
    }
    s += ",1," + motion + "\n";
  }
  return s;
}

std::string bvh_text(const std::vector<RecordedFrame>& frames, double rate_hz) {
  std::string s =
      "HIERARCHY\nROOT hand\n{\n  OFFSET 0.0 0.0 0.0\n"
      "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (int c = 0; c < model::kFingers; ++c) {
    const Chain& ch = kChains[c];
    std::string indent = "  ";
    for (int k = 0; k < model::kSlots; ++k) {
      s += indent + "JOINT " + model::kJointNames[c * model::kSlots + k] + "\n" + indent + "{\n";
      const double x = k == 0 ? ch.base_x : 0.0;
      const double y = k == 0 ? ch.base_y : ch.len[k - 1];
      s += indent + "  OFFSET ";
      hal::append_fixed(s, x, 4);
      s += ' ';
      hal::append_fixed(s, y, 4);
      s += " 0.0\n";
      s += indent + "  CHANNELS 3 Zrotation Xrotation Yrotation\n";
      indent += "  ";
    }
    s += indent + "End Site\n" + indent + "{\n" + indent + "  OFFSET 0.0 ";
    hal::append_fixed(s, ch.len[2], 4);
    s += " 0.0\n" + indent + "}\n";
    for (int k = 2; k >= 0; --k) {
      indent.resize(indent.size() - 2);
      s += indent + "}\n";
    }
  }
  s += "}\nMOTION\nFrames: " + std::to_string(frames.size()) + "\n";
  s += "Frame Time: ";
  hal::append_fixed(s, rate_hz > 0 ? 1.0 / rate_hz : 1.0 / 75.0, 9);
  s += '\n';
  for (const auto& f : frames) {
    s += "0.0 0.0 0.0 0.0 0.0 0.0";
    // Flexion about each joint's own X axis; BVH angles are degrees.
    for (int j = 0; j < hal::kJoints; ++j) {
      s += " 0.0 ";
      hal::append_fixed(s, f.angle_deg[j], 4);
      s += " 0.0";
    }
    s += "\n";
  }
  return s;
}

}  // namespace glovebridge::glovectl
