// Scoring helper: the estimator's ratio slots grouped by key motion, for the
// "dominant motion" share that evaluate() reports.
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "glovebridge/evaluation/methods.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::evaluation::detail {

// The estimator's ratio slots grouped by key motion (model::key_motion): the
// key motions sorted by name, and each slot's index among them. Built once per
// evaluation, so the per-frame vote below allocates nothing.
struct KeyMotions {
  std::vector<std::string> names;
  std::vector<std::size_t> of_slot;

  explicit KeyMotions(const std::vector<std::string>& motion_names) {
    // Only the first kMaxRatios slots can carry a ratio (so at most that many keys).
    const std::size_t slots = std::min(motion_names.size(), static_cast<std::size_t>(kMaxRatios));
    for (std::size_t k = 0; k < slots; ++k) names.push_back(model::key_motion(motion_names[k]));
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    for (std::size_t k = 0; k < slots; ++k)
      of_slot.push_back(static_cast<std::size_t>(
          std::lower_bound(names.begin(), names.end(), model::key_motion(motion_names[k])) -
          names.begin()));
  }

  // The key motion with the largest share of the mix, a share being the sum
  // of its variants' ratios (the first by name on a tie); "" without slots.
  std::string dominant(const Prediction& p) const {
    std::array<double, kMaxRatios> share{};
    std::array<bool, kMaxRatios> seen{};  // keys with a slot this frame
    for (int i = 0; i < p.motion_count && i < kMaxRatios; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (k >= of_slot.size()) continue;
      share[of_slot[k]] += p.ratio[k];
      seen[of_slot[k]] = true;
    }
    const std::string* best = nullptr;
    double most = -1;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (seen[k] && share[k] > most) {
        most = share[k];
        best = &names[k];
      }
    return best ? *best : std::string();
  }
};

}  // namespace glovebridge::evaluation::detail
