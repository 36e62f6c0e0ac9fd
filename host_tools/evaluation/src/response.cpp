#include "glovebridge/evaluation/response.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/fitting/resample.hpp"
#include "glovebridge/model/compile.hpp"
#include "glovebridge/sim/sensor_model.hpp"

namespace glovebridge::evaluation {
namespace {

using Angles = std::array<double, model::kJoints>;

core::Model compiled(const model::ModelSpec& spec) {
  const model::CompileResult c = model::compile(spec);
  if (!c.ok()) throw std::invalid_argument("model '" + spec.name + "' does not compile");
  return c.model;
}

Angles step(core::Estimator& est, const model::Calibration& cal, const sim::SensorVector& s) {
  core::Output o;
  est.step(sim::counts_from_sensors(cal, s), o);
  Angles a{};
  for (int j = 0; j < model::kJoints; ++j) a[j] = core::to_double(o.angle[j]);
  return a;
}

// Frame-to-frame output change on a held pose with noise: sum of squares and count.
void still(const core::Model& m, const model::Calibration& cal, const sim::SensorVector& pose,
           const ResponseOptions& o, std::mt19937_64& rng, double& sq, long long& n) {
  core::Estimator est(m);
  sim::SensorNoise noise;
  noise.sigma_deg = o.noise_deg;
  Angles prev{};
  for (int k = 0; k < o.still_frames; ++k) {
    const Angles a = step(est, cal, sim::apply_noise(pose, noise, rng));
    if (k > o.settle_frames)
      for (int j = 0; j < model::kJoints; ++j) {
        sq += (a[j] - prev[j]) * (a[j] - prev[j]);
        ++n;
      }
    prev = a;
  }
}

}  // namespace

Response measure_response(const model::ModelSpec& spec,
                          const std::vector<fitting::TrialData>& trials, const ResponseOptions& o) {
  if (trials.empty()) throw std::invalid_argument("response: no trials");
  model::ModelSpec smooth_spec = spec;
  smooth_spec.smooth.rate_hz = o.rate_hz;
  model::ModelSpec plain_spec = smooth_spec;
  plain_spec.smooth.enabled = false;
  const core::Model smooth = compiled(smooth_spec);
  const core::Model plain = compiled(plain_spec);
  // The smoothing alone, without the motion filter's own settling.
  model::ModelSpec smooth_only_spec = smooth_spec, plain_only_spec = plain_spec;
  smooth_only_spec.mix.sigma_deg = 0;
  plain_only_spec.mix.sigma_deg = 0;
  const core::Model smooth_only = compiled(smooth_only_spec);
  const core::Model plain_only = compiled(plain_only_spec);
  const model::Calibration& cal = spec.calibration;
  Response r;
  std::mt19937_64 rng(o.seed);
  double sq = 0, sq_plain = 0;
  long long n = 0, n_plain = 0;
  std::vector<int> steps, steps_whole;
  std::array<double, 11> lag_sq{};
  for (const fitting::TrialData& raw : trials) {
    const fitting::TrialData t = fitting::resample_uniform(raw, o.rate_hz);
    if (t.joints.size() < 2) continue;
    const sim::SensorVector first = sim::sensors_from_joints(t.joints.front());
    const sim::SensorVector last = sim::sensors_from_joints(t.joints.back());
    for (const auto& pose : {first, last}) {
      still(smooth, cal, pose, o, rng, sq, n);
      still(plain, cal, pose, o, rng, sq_plain, n_plain);
    }
    // Step response: settle on the first pose, then jump to the last; for the
    // smoothing alone, and for the whole method (the motion filter settles too).
    for (int whole = 0; whole < 2; ++whole) {
      core::Estimator est(whole ? smooth : smooth_only), ref(whole ? plain : plain_only);
      for (int k = 0; k < o.settle_frames; ++k) step(est, cal, first);
      const Angles from = step(ref, cal, first);
      Angles to{};
      for (int k = 0; k < 300; ++k) to = step(ref, cal, last);  // settled, filters included
      int frames = 0;
      for (int k = 1; k <= 100; ++k) {
        const Angles a = step(est, cal, last);
        bool done = true;
        for (int j = 0; j < model::kJoints; ++j) {
          const double change = to[j] - from[j];
          if (std::fabs(change) < 5.0) continue;
          if ((a[j] - from[j]) / change < o.step_fraction) done = false;
        }
        frames = k;
        if (done) break;
      }
      (whole ? steps_whole : steps).push_back(frames);
    }
    // The recorded movement, smoothed against unsmoothed.
    {
      core::Estimator est(smooth), ref(plain);
      std::vector<Angles> a, b;
      for (const auto& row : t.joints) {
        const sim::SensorVector s = sim::sensors_from_joints(row);
        a.push_back(step(est, cal, s));
        b.push_back(step(ref, cal, s));
        ++r.frames;
      }
      for (std::size_t lag = 0; lag < lag_sq.size(); ++lag)
        for (std::size_t k = lag; k < a.size(); ++k)
          for (int j = 0; j < model::kJoints; ++j)
            lag_sq[lag] += (a[k][j] - b[k - lag][j]) * (a[k][j] - b[k - lag][j]);
    }
  }
  r.jitter_rms_deg = n ? std::sqrt(sq / static_cast<double>(n)) : NAN;
  r.jitter_rms_unsmoothed_deg = n_plain ? std::sqrt(sq_plain / static_cast<double>(n_plain)) : NAN;
  std::sort(steps.begin(), steps.end());
  r.step_frames_worst = steps.empty() ? 0 : steps.back();
  r.step_frames_median = steps.empty() ? 0 : steps[steps.size() / 2];
  std::sort(steps_whole.begin(), steps_whole.end());
  r.step_frames_whole_worst = steps_whole.empty() ? 0 : steps_whole.back();
  r.step_frames_whole_median = steps_whole.empty() ? 0 : steps_whole[steps_whole.size() / 2];
  r.movement_lag_frames =
      static_cast<int>(std::min_element(lag_sq.begin(), lag_sq.end()) - lag_sq.begin());
  return r;
}

}  // namespace glovebridge::evaluation
