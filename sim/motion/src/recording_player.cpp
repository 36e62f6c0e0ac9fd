#include <algorithm>
#include <stdexcept>

#include "glovebridge/sim/hand_motion.hpp"

namespace glovebridge::sim {
namespace {

class RecordingPlayer final : public HandMotion {
 public:
  explicit RecordingPlayer(Recording rec) : rec_(std::move(rec)) {
    // Trials play back to back; each starts where the previous one ended.
    double start = 0;
    for (const Trial& tr : rec_.trials) {
      if (tr.t.empty()) continue;
      starts_.push_back(start);
      start += tr.t.back() - tr.t.front();
    }
    total_ = start;
  }

  bool at(double t, JointVector& j) const override {
    if (rec_.trials.empty() || t > total_) return false;
    const std::size_t k = trial_at(t);
    const Trial& tr = rec_.trials[k];
    const double local = tr.t.front() + (t - starts_[k]);
    auto it = std::upper_bound(tr.t.begin(), tr.t.end(), local);
    if (it == tr.t.begin()) {
      j = tr.joints.front();
    } else if (it == tr.t.end()) {
      j = tr.joints.back();
    } else {
      const std::size_t hi = static_cast<std::size_t>(it - tr.t.begin()), lo = hi - 1;
      const double span = tr.t[hi] - tr.t[lo];
      const double w = span > 0 ? (local - tr.t[lo]) / span : 0.0;
      for (int i = 0; i < kJointColumns; ++i)
        j[i] = tr.joints[lo][i] + (tr.joints[hi][i] - tr.joints[lo][i]) * w;
    }
    return true;
  }

  std::string label(double t) const override {
    if (rec_.trials.empty()) return "";
    return rec_.trials[trial_at(std::clamp(t, 0.0, total_))].motion;
  }

 private:
  std::size_t trial_at(double t) const {
    auto it = std::upper_bound(starts_.begin(), starts_.end(), t);
    return it == starts_.begin() ? 0 : static_cast<std::size_t>(it - starts_.begin()) - 1;
  }

  Recording rec_;
  std::vector<double> starts_;
  double total_ = 0;
};

}  // namespace

std::unique_ptr<HandMotion> make_recording_player(Recording rec) {
  return std::make_unique<RecordingPlayer>(std::move(rec));
}

}  // namespace glovebridge::sim
