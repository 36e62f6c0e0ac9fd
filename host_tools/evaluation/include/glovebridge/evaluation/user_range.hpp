#pragma once
// A user range calibration for a glove and a hand the model never saw: from a
// short stretch of the user's own sensor readings (never their joint angles),
// a per-finger gain and offset that put the user's open hand and closed hand
// where the training population's are. On a real glove this is eq. 4's
// calibration redone against the population instead of against a ruler: the
// board's counts-to-degrees line changes, nothing in the model does.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "glovebridge/fitting/dataset.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::evaluation {

// Low and high percentiles (5th, 95th) of S per finger, in degrees.
struct SensorSpan {
  std::array<double, model::kFingers> low{};
  std::array<double, model::kFingers> high{};
};

// s_calibrated = gain * s + offset, per finger.
struct SensorCorrection {
  std::array<double, model::kFingers> gain{1, 1, 1, 1, 1};
  std::array<double, model::kFingers> offset{};
};

// Who a trial belongs to: its subject, else a `suNN` token of its file name
// (graspdb14's names), else its file: one calibration per person.
std::string person_of(const fitting::TrialData& t);

// The span of the first `seconds` of one trial (all of it when shorter),
// resampled to `rate_hz`, through the simulated sensor S = MCP + PIP.
SensorSpan span_of(const fitting::TrialData& trial, double seconds, double rate_hz);

// The population's target: the mean over its trials of span_of each.
SensorSpan population_span(const std::vector<fitting::TrialData>& trials, double seconds,
                           double rate_hz);

// The correction taking `user` onto `target`: the offset moves the user's low
// percentile (the open hand every grasp starts from) onto the population's;
// with `with_gain` the gain also matches the spans (not on a finger whose user
// span is under 5 degrees; held within 0.5..2).
SensorCorrection correction(const SensorSpan& user, const SensorSpan& target, bool with_gain);

// Per person of `test`: the correction from that person's first trial (file
// order, then trial number, as loaded) over its first `seconds`.
std::map<std::string, SensorCorrection> user_corrections(
    const std::vector<fitting::TrialData>& test, const SensorSpan& target, double seconds,
    double rate_hz, bool with_gain);

}  // namespace glovebridge::evaluation
