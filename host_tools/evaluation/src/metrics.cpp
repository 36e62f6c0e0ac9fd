#include "glovebridge/evaluation/metrics.hpp"

#include <cmath>
#include <limits>

namespace glovebridge::evaluation {

double ErrorSum::rms() const {
  return n ? std::sqrt(sq / static_cast<double>(n)) : std::numeric_limits<double>::quiet_NaN();
}
double ErrorSum::mae() const {
  return n ? abs / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}
double HitCount::share() const {
  return frames ? static_cast<double>(hits) / static_cast<double>(frames)
                : std::numeric_limits<double>::quiet_NaN();
}

Group group_of(int joint) {
  if (joint < model::kSlots) return Group::thumb;
  switch (joint % model::kSlots) {
    case 0:
      return Group::mcp;
    case 1:
      return Group::pip;
    default:
      return Group::dip;
  }
}

void Metrics::add_frame(const fitting::Joints& truth, const fitting::Joints& estimate,
                        const std::string& label) {
  ++frames;
  ErrorSum& per_motion = motion[label];
  for (int j = 0; j < model::kJoints; ++j) {
    const auto ji = static_cast<std::size_t>(j);
    const double e = estimate[ji] - truth[ji];
    overall.add(e);
    if (j != 0) without_cmc.add(e);  // joint 0 is thumb_cmc (kJointNames)
    joint[ji].add(e);
    group[static_cast<std::size_t>(group_of(j))].add(e);
    per_motion.add(e);
  }
}

void Metrics::merge(const Metrics& o) {
  frames += o.frames;
  overall.merge(o.overall);
  without_cmc.merge(o.without_cmc);
  for (std::size_t j = 0; j < joint.size(); ++j) joint[j].merge(o.joint[j]);
  for (std::size_t g = 0; g < group.size(); ++g) group[g].merge(o.group[g]);
  for (const auto& [k, v] : o.motion) motion[k].merge(v);
  has_ratios = has_ratios || o.has_ratios;
  dominant.frames += o.dominant.frames;
  dominant.hits += o.dominant.hits;
  for (const auto& [k, v] : o.dominant_by_motion) {
    dominant_by_motion[k].frames += v.frames;
    dominant_by_motion[k].hits += v.hits;
  }
}

}  // namespace glovebridge::evaluation
