// Fold helpers shared by the outer cross-validation (folds.cpp) and the
// nested tuning (tuning.cpp): who trains, who calibrates, who is scored.
#pragma once

#include <string>
#include <vector>

#include "glovebridge/evaluation/evaluate.hpp"

namespace glovebridge::evaluation::detail {

// Leave `held_out` out: the others train, its trial `calibration_trial` (when
// > 0) is its user calibration, the rest of its trials are scored.
void split_subject(const std::vector<fitting::TrialData>& trials, const std::string& held_out,
                   int calibration_trial, Training& train, std::vector<fitting::TrialData>& test);

// The distinct trial numbers, ascending.
std::vector<int> trial_numbers(const std::vector<fitting::TrialData>& trials);

// The motions' names in model order (the ratio slots' order).
std::vector<std::string> motion_names(const model::ModelSpec& spec);

}  // namespace glovebridge::evaluation::detail
