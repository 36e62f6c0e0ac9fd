// The 15 flexion angles from a hand BVH: each joint's from its own rotation,
// signed, about its flexion axis, for the skeletons in the table below.
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "glovebridge/fitting/bvh.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::fitting {
namespace {

enum class Rule {
  // The joint's rotation channel about this axis is the flexion (what
  // `glovectl record --bvh` writes: every joint turns about its own X axis).
  channel,
  // The angle from the parent bone (the joint's offset) to the child bone
  // (the first child joint's offset, or the joint's own offset where the
  // child is a zero-length End Site), both in the parent's frame, about the
  // flexion axis and in the plane across it: the joint's rotation about its
  // flexion channel's axis, measured from the straight finger. Abduction and
  // twist, about other axes, do not count.
  bones,
  // As bones, about the flexion axis of the child joint carried by this
  // joint's rotation: a finger MCP whose three channels all move (flexion and
  // abduction in one rotation) bends about the axis its PIP hinge bends about.
  bones_child_axis,
};

struct JointSource {
  std::string name;  // the BVH joint
  Rule rule = Rule::channel;
};

struct Skeleton {
  std::string name;
  char axis;  // the flexion channel's axis (Rule::channel, and bones' axis)
  // A right hand's fingers point along -X from the wrist in this skeleton
  // (reference_joint's offset x < 0); a file whose reference joint points
  // along +X is the mirror image (a left hand), every rotation's sign flipped.
  std::string reference_joint;                     // empty: never mirrored
  std::array<JointSource, model::kJoints> joints;  // in model::kJointNames' order
};

// What `glovectl record --bvh` writes (recording_writer.cpp): each joint
// named as in model::kJointNames, turning about its own X axis. Made from the
// names themselves, so the reader always knows what the writer wrote.
Skeleton record_skeleton() {
  Skeleton s{"glovectl record --bvh", 'X', "", {}};
  for (int j = 0; j < model::kJoints; ++j) s.joints[j] = {model::kJointNames[j], Rule::channel};
  return s;
}

// ManipNet (Zhang et al. 2021, ../shared/data/manipnet-mocap/source): a WRIST
// root; thumb THUMB_CMC_FE, THUMB_CMC_AA (abduction, not read), THUMB_MCP_FE,
// THUMB_IP_FE; per finger F_MCP (3 moving channels), F_PIP_FE and F_DIP_FE
// (Y X Z, only Z moving: a fixed pre-rotation, then flexion about Z). The
// fingers' rule written once, for the four of them.
Skeleton manipnet_skeleton() {
  Skeleton s{"ManipNet", 'Z', "MIDDLE_MCP", {}};
  s.joints[0] = {"THUMB_CMC_FE", Rule::bones};
  s.joints[1] = {"THUMB_MCP_FE", Rule::bones};
  s.joints[2] = {"THUMB_IP_FE", Rule::bones};
  const char* const fingers[] = {"INDEX", "MIDDLE", "RING", "PINKY"};  // index .. little
  for (int f = 1; f < model::kFingers; ++f) {
    const std::string finger = fingers[f - 1];
    auto* joint = &s.joints[static_cast<std::size_t>(f * model::kSlots)];
    joint[0] = {finger + "_MCP", Rule::bones_child_axis};
    joint[1] = {finger + "_PIP_FE", Rule::bones};
    joint[2] = {finger + "_DIP_FE", Rule::bones};
  }
  return s;
}

const std::array<Skeleton, 2>& skeletons() {
  static const std::array<Skeleton, 2> known{record_skeleton(), manipnet_skeleton()};
  return known;
}

int find_joint(const Bvh& bvh, const std::string& name) {
  for (std::size_t j = 0; j < bvh.joints.size(); ++j)
    if (bvh.joints[j].name == name) return static_cast<int>(j);
  return -1;
}

int first_child(const Bvh& bvh, int joint) {
  for (std::size_t j = 0; j < bvh.joints.size(); ++j)
    if (bvh.joints[j].parent == joint) return static_cast<int>(j);
  return -1;
}

Eigen::Vector3d unit_axis(char axis) {
  return axis == 'X'   ? Eigen::Vector3d::UnitX()
         : axis == 'Y' ? Eigen::Vector3d::UnitY()
                       : Eigen::Vector3d::UnitZ();
}

// The angle in degrees from a to b about `axis`, in the plane across it.
double angle_about(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   const Eigen::Vector3d& axis) {
  const Eigen::Vector3d pa = a - a.dot(axis) * axis, pb = b - b.dot(axis) * axis;
  return std::atan2(pa.cross(pb).dot(axis), pa.dot(pb)) * 180.0 / M_PI;
}

// What one of the 15 joints reads from, resolved against the file.
struct Resolved {
  int joint = -1, child = -1;
  Rule rule = Rule::channel;
  int channel_column = -1;     // Rule::channel
  Eigen::Vector3d child_bone;  // bones: in the joint's own frame
};

double flexion(const Bvh& bvh, const Skeleton& s, const Resolved& r, int frame) {
  if (r.rule == Rule::channel) return bvh.frames[frame][r.channel_column];
  const Eigen::Matrix3d rot = local_rotation(bvh, r.joint, frame);
  Eigen::Vector3d axis = unit_axis(s.axis);  // in the joint's own frame
  if (r.rule == Rule::bones_child_axis) axis = local_rotation(bvh, r.child, frame) * axis;
  axis = rot * axis;  // in the parent's, where both bones are
  return angle_about(bvh.joints[r.joint].offset, rot * r.child_bone, axis.normalized());
}

Resolved resolve(const Bvh& bvh, const Skeleton& s, const JointSource& src) {
  Resolved r;
  r.rule = src.rule;
  r.joint = find_joint(bvh, src.name);
  if (src.rule == Rule::channel) {
    const auto k = bvh.joints[r.joint].channels.find(s.axis);
    if (k == std::string::npos)
      throw sim::RecordingError(bvh.path + ": joint " + src.name + " has no " + s.axis +
                                "rotation channel");
    r.channel_column = bvh.joints[r.joint].first_column + static_cast<int>(k);
    return r;
  }
  r.child = first_child(bvh, r.joint);
  const bool child_has_length = r.child >= 0 && bvh.joints[r.child].offset.norm() > 1e-9;
  // A zero-length End Site: the distal bone taken along the joint's own
  // offset (as straight at zero rotation), so the angle is the rotation's.
  r.child_bone = child_has_length ? bvh.joints[r.child].offset : bvh.joints[r.joint].offset;
  if (src.rule == Rule::bones_child_axis &&
      (r.child < 0 || bvh.joints[r.child].channels.find(s.axis) == std::string::npos))
    throw sim::RecordingError(bvh.path + ": joint " + src.name +
                              " has no child with a flexion channel");
  if (bvh.joints[r.joint].offset.norm() < 1e-9 || r.child_bone.norm() < 1e-9)
    throw sim::RecordingError(bvh.path + ": joint " + src.name + " has a zero-length bone");
  return r;
}

const Skeleton* skeleton_of(const Bvh& bvh) {
  for (const Skeleton& s : skeletons()) {
    bool all = true;
    for (const JointSource& j : s.joints) all = all && find_joint(bvh, j.name) >= 0;
    if (all) return &s;
  }
  return nullptr;
}

}  // namespace

Eigen::Matrix3d local_rotation(const Bvh& bvh, int joint, int frame) {
  const BvhJoint& j = bvh.joints[joint];
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (std::size_t k = 0; k < j.channels.size(); ++k)
    if (j.channels[k] >= 'X' && j.channels[k] <= 'Z')
      r = r * Eigen::AngleAxisd(bvh.frames[frame][j.first_column + k] * M_PI / 180.0,
                                unit_axis(j.channels[k]))
                  .toRotationMatrix();
  return r;
}

sim::Recording read_bvh_recording(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw sim::RecordingError(path + ": cannot open");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const Bvh bvh = parse_bvh(text, path);
  const Skeleton* s = skeleton_of(bvh);
  if (!s) {
    std::string known;
    for (const Skeleton& k : skeletons()) known += std::string(known.empty() ? "" : ", ") + k.name;
    throw sim::RecordingError(path + ": not a hand skeleton this reader knows (" + known +
                              "; docs/FITTING.md)");
  }
  Resolved joints[model::kJoints];
  for (int j = 0; j < model::kJoints; ++j) joints[j] = resolve(bvh, *s, s->joints[j]);
  double sign = 1;
  if (!s->reference_joint.empty()) {
    const int ref = find_joint(bvh, s->reference_joint);
    if (ref >= 0 && bvh.joints[ref].offset.x() > 0) sign = -1;  // the mirror image
  }
  sim::Recording rec;
  rec.path = path;
  rec.subject = sim::subject_from_path(path);
  sim::Trial trial;
  trial.first_line = bvh.first_frame_line;
  for (std::size_t f = 0; f < bvh.frames.size(); ++f) {
    trial.t.push_back(static_cast<double>(f) * bvh.frame_time);
    sim::JointVector v{};
    for (int j = 0; j < model::kJoints; ++j)
      v[j] = sign * flexion(bvh, *s, joints[j], static_cast<int>(f));
    trial.joints.push_back(v);
  }
  rec.trials.push_back(std::move(trial));
  return rec;
}

}  // namespace glovebridge::fitting
