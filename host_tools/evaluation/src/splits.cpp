#include "splits.hpp"

#include <algorithm>

namespace glovebridge::evaluation::detail {

void split_subject(const std::vector<fitting::TrialData>& trials, const std::string& held_out,
                   int calibration_trial, Training& train, std::vector<fitting::TrialData>& test) {
  for (const auto& t : trials) {
    if (t.subject != held_out)
      train.population.push_back(t);
    else if (calibration_trial > 0 && t.number == calibration_trial)
      train.calibration.push_back(t);
    else
      test.push_back(t);
  }
}

std::vector<int> trial_numbers(const std::vector<fitting::TrialData>& trials) {
  std::vector<int> numbers;
  for (const auto& t : trials) numbers.push_back(t.number);
  std::sort(numbers.begin(), numbers.end());
  numbers.erase(std::unique(numbers.begin(), numbers.end()), numbers.end());
  return numbers;
}

std::vector<std::string> motion_names(const model::ModelSpec& spec) {
  std::vector<std::string> names;
  for (const auto& motion : spec.motions) names.push_back(motion.name);
  return names;
}

}  // namespace glovebridge::evaluation::detail
