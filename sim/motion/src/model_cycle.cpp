// The default simulation (issue 13): a hand that performs the model's own
// motions in turn, so the motion mix has something it knows to recognise.
// Each motion p takes one period: the sensors walk along the model's
// reference trajectory T_p from its first (open) point to its last
// (completed) point over 40 % of it, hold 20 %, and walk back over 40 %.
// Arc length along the polyline is eased with a smoothstep.
//
// The glove's sensors see only S (sensor_model.cpp: the thumb's MCP + IP, a
// finger's MCP + PIP), so the joints are a plausible split of S: MCP 55 %,
// PIP (thumb IP) 45 %, DIP two thirds of PIP, thumb CMC following the thumb's
// S. Then sensors_from_joints() gives back exactly the trajectory's S.
#include <algorithm>
#include <cmath>

#include "glovebridge/sim/hand_motion.hpp"

namespace glovebridge::sim {
namespace {

using Point = std::array<double, model::kFingers>;

class ModelCycle final : public HandMotion {
 public:
  ModelCycle(const model::ModelSpec& spec, double period) : period_(period > 0.1 ? period : 0.1) {
    for (const auto& m : spec.motions) {
      if (m.trajectory.empty()) continue;
      Path p;
      p.name = m.name;
      p.points = m.trajectory;
      p.cumulative.push_back(0);
      for (std::size_t i = 1; i < p.points.size(); ++i) {
        double d2 = 0;
        for (int f = 0; f < model::kFingers; ++f) {
          const double d = p.points[i][f] - p.points[i - 1][f];
          d2 += d * d;
        }
        p.cumulative.push_back(p.cumulative.back() + std::sqrt(d2));
      }
      paths_.push_back(std::move(p));
    }
  }

  bool at(double t, JointVector& j) const override {
    if (paths_.empty()) {
      j.fill(0);
      return true;
    }
    const double cycles = t < 0 ? 0 : t / period_;
    const Path& p = paths_[static_cast<std::size_t>(cycles) % paths_.size()];
    const double phase = cycles - std::floor(cycles);
    double u = phase < 0.4 ? phase / 0.4 : phase < 0.6 ? 1.0 : (1.0 - phase) / 0.4;
    u = u * u * (3 - 2 * u);
    const Point s = p.along(u * p.cumulative.back());
    j[0] = 0.8 * s[0];  // thumb CMC: opposition grows with the thumb's flexion
    j[1] = 0.55 * s[0];
    j[2] = 0.45 * s[0];
    for (int f = 1; f < model::kFingers; ++f) {
      j[f * 3 + 0] = 0.55 * s[f];
      j[f * 3 + 1] = 0.45 * s[f];
      j[f * 3 + 2] = 0.3 * s[f];
    }
    return true;
  }

  std::string label(double t) const override {
    if (paths_.empty()) return "";
    const double cycles = t < 0 ? 0 : t / period_;
    return paths_[static_cast<std::size_t>(cycles) % paths_.size()].name;
  }

 private:
  struct Path {
    std::string name;
    std::vector<Point> points;
    std::vector<double> cumulative;  // arc length up to each point
    Point along(double len) const {
      if (points.size() == 1 || cumulative.back() <= 0) return points.front();
      const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), len);
      const std::size_t i = std::clamp<std::size_t>(it - cumulative.begin(), 1, points.size() - 1);
      const double seg = cumulative[i] - cumulative[i - 1];
      const double w = seg > 0 ? std::clamp((len - cumulative[i - 1]) / seg, 0.0, 1.0) : 0.0;
      Point s{};
      for (int f = 0; f < model::kFingers; ++f)
        s[f] = points[i - 1][f] + w * (points[i][f] - points[i - 1][f]);
      return s;
    }
  };
  double period_;
  std::vector<Path> paths_;
};

}  // namespace

std::unique_ptr<HandMotion> make_model_cycle(const model::ModelSpec& spec, double period_s) {
  return std::make_unique<ModelCycle>(spec, period_s);
}

}  // namespace glovebridge::sim
