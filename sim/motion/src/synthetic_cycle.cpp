#include <array>
#include <cmath>

#include "glovebridge/sim/hand_motion.hpp"

namespace glovebridge::sim {
namespace {

// Completed poses in flat CSV order: thumb cmc mcp ip, then mcp pip dip per finger.
// Chosen by hand to look like each grasp (degrees, flexion positive).
const JointVector kOpen = {5, 5, 5, 5, 5, 2, 5, 5, 2, 5, 5, 2, 5, 5, 2};
const JointVector kGrip = {30, 35, 40, 60, 85, 45, 65, 90, 50, 65, 90, 50, 60, 85, 45};
const JointVector kPinch = {40, 30, 30, 45, 55, 25, 25, 30, 15, 15, 20, 10, 10, 15, 8};
const JointVector kClamp = {15, 10, 10, 55, 20, 8, 60, 25, 10, 55, 20, 8, 50, 18, 8};

struct Key {
  const char* name;
  const JointVector* pose;
};
const std::array<Key, 3> kKeys = {{{"grip", &kGrip}, {"pinch", &kPinch}, {"clamp", &kClamp}}};

class SyntheticCycle final : public HandMotion {
 public:
  explicit SyntheticCycle(double period) : period_(period > 0.1 ? period : 0.1) {}

  bool at(double t, JointVector& j) const override {
    const double cycles = t < 0 ? 0 : t / period_;
    const auto k = static_cast<std::size_t>(cycles) % kKeys.size();
    const double phase = cycles - std::floor(cycles);  // 0..1 within one grasp
    // Close over the first 40 %, hold 20 %, open over the last 40 %.
    double closure = phase < 0.4 ? phase / 0.4 : (phase < 0.6 ? 1.0 : (1.0 - phase) / 0.4);
    closure = 0.5 - 0.5 * std::cos(3.14159265358979 * closure);  // smooth start and stop
    const JointVector& goal = *kKeys[k].pose;
    for (int i = 0; i < kJointColumns; ++i) j[i] = kOpen[i] + (goal[i] - kOpen[i]) * closure;
    return true;
  }

  std::string label(double t) const override {
    const double cycles = t < 0 ? 0 : t / period_;
    return kKeys[static_cast<std::size_t>(cycles) % kKeys.size()].name;
  }

 private:
  double period_;
};

}  // namespace

std::unique_ptr<HandMotion> make_synthetic_cycle(double period_s) {
  return std::make_unique<SyntheticCycle>(period_s);
}

}  // namespace glovebridge::sim
