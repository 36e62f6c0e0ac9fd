#pragma once
// Joint recordings as fitting and evaluation see them: one TrialData per
// repetition (open hand to completed motion), labelled with its subject and
// motion. Reading and validating the joint CSV format is sim/recording's job;
// this layer only chooses and renames motion labels.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::fitting {

using Joints = std::array<double, model::kJoints>;    // flat order, degrees
using Sensors = std::array<double, model::kFingers>;  // eq. 4 output S, degrees

struct TrialData {
  std::string subject;  // "S3"; "" when the recording names none
  std::string motion;   // label after mapping; "" when unlabelled
  std::string origin;   // "path:line" of the trial's first row, for messages
  int number = 1;       // the trial column's value
  std::vector<double> t;
  std::vector<Joints> joints;
};

enum class LabelSource {
  column,   // the `motion` column
  file,     // the file name without its `S<k>_` subject prefix and extension
  variant,  // "column/file": the motion, with the object as its variant
};

struct LabelOptions {
  LabelSource source = LabelSource::column;
  // label -> motion. Empty keeps every label. When not empty it also chooses:
  // a trial whose label is not a key is left out. With `variant` the map
  // applies to the column's label; the variant is appended after it.
  std::map<std::string, std::string> map;
};

// "screwdriver=grip,ziptie=pinch,scissors" (a bare name maps to itself).
// Throws std::invalid_argument naming the bad entry.
std::map<std::string, std::string> parse_motion_map(const std::string& text);

// Every joint angle read must lie within +-kPlausibleJointDeg degrees.
inline constexpr int kPlausibleJointDeg = 180;

// Reads a joint CSV or hand BVH file (bvh.hpp), or every *.csv and *.bvh in a
// folder (sorted by path).
// Throws std::runtime_error naming file, line and column on bad input,
// including a joint angle outside +-kPlausibleJointDeg.
std::vector<TrialData> load_trials(const std::string& path, const LabelOptions& labels);

// The data README's sensor model: S = mcp + pip per finger, thumb mcp + ip.
Sensors sensors_of(const Joints& joints);

std::vector<std::string> subjects_of(const std::vector<TrialData>& trials);  // sorted, unique
std::vector<std::string> motions_of(const std::vector<TrialData>& trials);   // sorted, unique

}  // namespace glovebridge::fitting
