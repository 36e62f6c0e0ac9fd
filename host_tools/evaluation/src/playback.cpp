// Playback: every trial through the simulated glove into one estimator, scored
// frame by frame (evaluate()).
#include <algorithm>
#include <map>
#include <random>
#include <tuple>

#include "glovebridge/evaluation/evaluate.hpp"
#include "glovebridge/fitting/resample.hpp"
#include "key_motions.hpp"

namespace glovebridge::evaluation {
namespace {

// FNV-1a: a stable seed per trial, so every method and every fold sees the
// same noise on the same trial (a paired comparison).
std::uint64_t trial_seed(std::uint64_t seed, const fitting::TrialData& t) {
  std::uint64_t h = 1469598103934665603ull ^ seed;
  for (unsigned char c : t.origin) h = (h ^ c) * 1099511628211ull;
  return h;
}

// A session's order: by subject, then trial number, then file; within that,
// each next trial is the first one left whose key motion differs from the one
// just played (the two harness objects of one number are not played back to
// back), so consecutive grasps differ wherever they can.
std::vector<const fitting::TrialData*> session_order(std::vector<const fitting::TrialData*> left) {
  std::stable_sort(left.begin(), left.end(), [](const auto* a, const auto* b) {
    return std::tie(a->subject, a->number, a->origin) < std::tie(b->subject, b->number, b->origin);
  });
  std::vector<const fitting::TrialData*> out;
  while (!left.empty()) {
    auto next = left.begin();
    if (!out.empty()) {
      const fitting::TrialData& last = *out.back();
      for (auto it = left.begin(); it != left.end(); ++it) {
        if ((*it)->subject != left.front()->subject || (*it)->number != left.front()->number) break;
        if (model::key_motion((*it)->motion) != model::key_motion(last.motion)) {
          next = it;
          break;
        }
      }
    }
    out.push_back(*next);
    left.erase(next);
  }
  return out;
}

}  // namespace

Metrics evaluate(const std::vector<fitting::TrialData>& trials, FrameEstimator& estimator,
                 const model::Calibration& cal, const std::vector<std::string>& motion_names,
                 const EvalOptions& options) {
  Metrics m;
  const detail::KeyMotions keys(motion_names);
  std::vector<const fitting::TrialData*> order;
  for (const fitting::TrialData& t : trials) order.push_back(&t);
  if (options.continuous) order = session_order(order);
  const std::string* session = nullptr;  // the subject whose session is playing
  const std::map<std::string, SensorCorrection> corrections =
      options.user_range_seconds > 0
          ? user_corrections(trials, options.range_target, options.user_range_seconds,
                             options.rate_hz, options.user_range_gain)
          : std::map<std::string, SensorCorrection>{};
  for (const fitting::TrialData* raw_ptr : order) {
    const fitting::TrialData& raw = *raw_ptr;
    const std::string label = model::key_motion(raw.motion);
    const fitting::TrialData trial = fitting::resample_uniform(raw, options.rate_hz);
    std::mt19937_64 rng(trial_seed(options.seed, raw));
    sim::SensorNoise noise;
    noise.sigma_deg = options.noise_deg;
    std::normal_distribution<double> unit(0.0, 1.0);
    for (int f = 0; f < model::kFingers; ++f) {
      noise.gain_error[static_cast<std::size_t>(f)] = options.gain_error * unit(rng);
      noise.offset_error[static_cast<std::size_t>(f)] = options.offset_error_deg * unit(rng);
    }
    if (!options.continuous || session == nullptr || *session != raw.subject) estimator.reset();
    session = &raw.subject;
    const auto own_range = corrections.find(person_of(raw));
    const double t0 = trial.t.front();
    const double duration = trial.t.back() - t0;
    const std::size_t n = trial.t.size();
    Prediction p;
    for (std::size_t k = 0; k < n; ++k) {
      sim::SensorVector s = sim::sensors_from_joints(trial.joints[k]);
      if (options.noise_deg > 0 || options.gain_error > 0 || options.offset_error_deg > 0)
        s = sim::apply_noise(s, noise, rng);
      if (own_range != corrections.end())
        for (std::size_t f = 0; f < s.size(); ++f)
          s[f] = own_range->second.gain[f] * s[f] + own_range->second.offset[f];
      estimator.step(sim::counts_from_sensors(cal, s), p);
      m.add_frame(trial.joints[k], p.angle, label);
      if (p.motion_count > 0) m.has_ratios = true;
      // Second half by normalised time (by row when the trial has no duration).
      const double u = duration > 0 ? (trial.t[k] - t0) / duration
                                    : static_cast<double>(k) /
                                          static_cast<double>(std::max<std::size_t>(n - 1, 1));
      if (p.motion_count > 0 && !label.empty() && u >= 0.5) {
        const bool hit = keys.dominant(p) == label;
        m.dominant.frames += 1;
        m.dominant.hits += hit ? 1 : 0;
        HitCount& h = m.dominant_by_motion[label];
        h.frames += 1;
        h.hits += hit ? 1 : 0;
      }
    }
  }
  return m;
}

}  // namespace glovebridge::evaluation
