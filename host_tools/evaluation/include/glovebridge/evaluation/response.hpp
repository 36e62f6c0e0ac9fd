#pragma once
// How still a still hand looks and how fast a movement is followed: the
// natural method's smoothing trade-off, measured (docs/ACCURACY.md, "Natural
// output"). Both run the fixed-point core frame by frame at `rate_hz`.
#include <cstdint>
#include <vector>

#include "glovebridge/fitting/dataset.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::evaluation {

struct ResponseOptions {
  double rate_hz = 75.0;   // the glove's frame rate
  double noise_deg = 2.0;  // Gaussian noise on S for the still hand
  int still_frames = 300;  // per pose, of which the first `settle` are not scored
  int settle_frames = 50;
  double step_fraction = 0.9;  // a step counts as followed once this share is covered
  std::uint64_t seed = 1;
};

struct Response {
  // Still hand: each trial's first and last pose held, noise added; RMS over
  // the 15 joints of the frame-to-frame change of the output.
  double jitter_rms_deg = 0;
  double jitter_rms_unsmoothed_deg = 0;  // the same model with smoothing off
  // A step from each trial's first pose to its last (no noise): frames until
  // every joint that moves by 5 degrees or more has covered step_fraction of
  // its change; the worst and the median over trials. First for the smoothing
  // alone (both runs with inverse-distance ratios), then for the whole method,
  // where the motion filter must also move its belief to the new motion.
  int step_frames_worst = 0;
  double step_frames_median = 0;
  int step_frames_whole_worst = 0;
  double step_frames_whole_median = 0;
  // The recorded movements (no noise): the delay in frames, 0..10, that best
  // aligns the smoothed output with the unsmoothed one.
  int movement_lag_frames = 0;
  long long frames = 0;  // frames of recorded movement
};

Response measure_response(const model::ModelSpec& spec,
                          const std::vector<fitting::TrialData>& trials,
                          const ResponseOptions& options);

}  // namespace glovebridge::evaluation
