#pragma once
// Error accumulators for `glovectl eval`: RMS and mean absolute error in
// degrees over all joints, per joint, per group and per motion label, and the
// share of late frames whose largest mix ratio names the labelled motion.
#include <array>
#include <map>
#include <string>

#include "glovebridge/fitting/dataset.hpp"

namespace glovebridge::evaluation {

struct ErrorSum {
  double sq = 0;
  double abs = 0;
  long long n = 0;
  void add(double e) {
    sq += e * e;
    abs += e < 0 ? -e : e;
    ++n;
  }
  void merge(const ErrorSum& o) {
    sq += o.sq;
    abs += o.abs;
    n += o.n;
  }
  double rms() const;  // NaN when empty
  double mae() const;
};

// The groups of the report: the four fingers' MCP, PIP and DIP joints, and the
// thumb's three (CMC, MCP, IP), which the fingers' anatomy names do not fit.
enum class Group { mcp, pip, dip, thumb };
inline constexpr int kGroups = 4;
inline constexpr std::array<const char*, kGroups> kGroupNames = {"mcp", "pip", "dip", "thumb"};
Group group_of(int joint);

struct HitCount {
  long long frames = 0;
  long long hits = 0;
  double share() const;  // NaN when no frames
};

struct Metrics {
  long long frames = 0;
  ErrorSum overall;
  // The 14 joints without thumb_cmc: the CyberGlove's thumb rotation sensor,
  // which no sensor of the 5-sensor glove sees and whose zero differs by lab
  // (it rests near 39 degrees in graspdb14, near 0 in west-hogan-r2g).
  ErrorSum without_cmc;
  std::array<ErrorSum, model::kJoints> joint{};
  std::array<ErrorSum, kGroups> group{};
  std::map<std::string, ErrorSum> motion;  // by label; unlabelled frames under ""
  // Dominant motion: only for methods that mix motions, over labelled frames in
  // the second half (normalised time >= 0.5) of each trial.
  bool has_ratios = false;
  HitCount dominant;
  std::map<std::string, HitCount> dominant_by_motion;
  std::string tuned;  // the settings nested cross-validation chose, when it ran

  void add_frame(const fitting::Joints& truth, const fitting::Joints& estimate,
                 const std::string& motion);
  void merge(const Metrics& other);
};

}  // namespace glovebridge::evaluation
