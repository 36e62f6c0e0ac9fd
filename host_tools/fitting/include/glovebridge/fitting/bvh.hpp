#pragma once
// Hand motion in BVH (Biovision hierarchy): a skeleton of joints with offsets
// and rotation channels, then one line of channel values a frame. The reader
// turns a known hand skeleton's rotations into the 15 flexion angles of the
// joint CSV format (../shared/data/README.md), so that fit and eval read
// optical motion capture as they read a glove's joint CSV.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "glovebridge/sim/joint_csv.hpp"

namespace glovebridge::fitting {

struct BvhJoint {
  std::string name;
  int parent = -1;                    // index into Bvh::joints; -1 for the root
  Eigen::Vector3d offset{0, 0, 0};    // from the parent joint, in the parent's frame
  Eigen::Vector3d end_site{0, 0, 0};  // the End Site's offset, when the joint has one
  std::string channels;               // "xyzYXZ": lower case position, upper case rotation
  int first_column = 0;               // of its channels in a frame line
};

struct Bvh {
  std::string path;
  std::vector<BvhJoint> joints;  // in file order: a parent before its children
  double frame_time = 0;         // seconds
  int first_frame_line = 0;      // line of the first frame, for messages
  std::vector<std::vector<double>> frames;
};

// Throws sim::RecordingError "FILE:LINE: reason" on anything malformed.
Bvh parse_bvh(const std::string& text, const std::string& path);

// The joint's rotation in its parent's frame at `frame`: the product of its
// rotation channels in file order (BVH's convention, angles in degrees).
Eigen::Matrix3d local_rotation(const Bvh& bvh, int joint, int frame);

// A BVH file as a joint recording: one trial, t = frame * frame time, each of
// the 15 joints' flexion from its own rotation (bvh_skeletons.cpp names the
// joints of each skeleton read). Throws sim::RecordingError naming the file
// when the skeleton is none of them.
sim::Recording read_bvh_recording(const std::string& path);

}  // namespace glovebridge::fitting
