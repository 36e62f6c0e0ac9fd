// Nested tuning of the natural method (RunOptions::tune).
#pragma once

#include <string>
#include <utility>

#include "glovebridge/evaluation/evaluate.hpp"

namespace glovebridge::evaluation::detail {

// Nested cross-validation: every candidate of the grid scored on the inner
// folds of `train` (mean RMS, or mean share of wrong-motion frames then RMS:
// RunOptions::tune_by); returns the best and a note of the choice.
std::pair<fitting::NaturalOptions, std::string> tune_natural(const Training& train,
                                                             const RunOptions& options);

}  // namespace glovebridge::evaluation::detail
