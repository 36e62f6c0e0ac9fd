#pragma once
// Resampling of a trial: to a uniform rate (the recordings are sampled at an
// irregular 30-200 Hz with held values, so raw rows over-weight slow updates),
// and to K points of normalised time (the paper's alignment of start and end).
#include <vector>

#include "glovebridge/fitting/dataset.hpp"

namespace glovebridge::fitting {

// The trial at t0, t0 + 1/rate, ... up to its last time, by linear interpolation
// between rows. rate_hz <= 0 returns the trial unchanged. Throws
// std::runtime_error naming the trial when time goes backwards.
TrialData resample_uniform(const TrialData& trial, double rate_hz);

// Joints at u = k / (K - 1), k = 0..K-1, u the normalised time from the first
// to the last row. A trial of zero duration is normalised by row index.
std::vector<Joints> resample_normalised(const TrialData& trial, int points);

}  // namespace glovebridge::fitting
