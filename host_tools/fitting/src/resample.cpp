#include "glovebridge/fitting/resample.hpp"

#include <cmath>
#include <stdexcept>

namespace glovebridge::fitting {
namespace {

Joints lerp(const Joints& a, const Joints& b, double w) {
  Joints r;
  for (int j = 0; j < model::kJoints; ++j) r[j] = a[j] + w * (b[j] - a[j]);
  return r;
}

void check_time(const TrialData& trial) {
  if (trial.t.empty() || trial.t.size() != trial.joints.size())
    throw std::runtime_error(trial.origin + ": trial has no rows");
  for (std::size_t i = 1; i < trial.t.size(); ++i)
    if (trial.t[i] < trial.t[i - 1])
      throw std::runtime_error(trial.origin + ": time goes backwards at row " +
                               std::to_string(i + 1) + " of the trial");
}

// Joints at time x; `cursor` walks forward so a sweep over increasing x is linear.
Joints at_time(const TrialData& trial, double x, std::size_t& cursor) {
  const std::size_t n = trial.t.size();
  while (cursor + 1 < n && trial.t[cursor + 1] <= x) ++cursor;
  if (cursor + 1 >= n || x <= trial.t[cursor]) return trial.joints[cursor];
  const double dt = trial.t[cursor + 1] - trial.t[cursor];
  return lerp(trial.joints[cursor], trial.joints[cursor + 1], (x - trial.t[cursor]) / dt);
}

}  // namespace

TrialData resample_uniform(const TrialData& trial, double rate_hz) {
  check_time(trial);
  if (rate_hz <= 0) return trial;
  TrialData out = trial;
  out.t.clear();
  out.joints.clear();
  const double t0 = trial.t.front();
  const double duration = trial.t.back() - t0;
  // Index-based times: no drift from adding 1/rate repeatedly.
  const auto count = static_cast<std::size_t>(std::floor(duration * rate_hz + 1e-9)) + 1;
  std::size_t cursor = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double x = t0 + static_cast<double>(k) / rate_hz;
    out.t.push_back(x);
    out.joints.push_back(at_time(trial, x, cursor));
  }
  return out;
}

std::vector<Joints> resample_normalised(const TrialData& trial, int points) {
  check_time(trial);
  if (points < 2) throw std::invalid_argument("resampling needs at least 2 points");
  std::vector<Joints> out;
  out.reserve(static_cast<std::size_t>(points));
  const double t0 = trial.t.front();
  const double duration = trial.t.back() - t0;
  const std::size_t n = trial.t.size();
  std::size_t cursor = 0;
  for (int k = 0; k < points; ++k) {
    const double u = static_cast<double>(k) / (points - 1);
    if (duration > 0) {
      out.push_back(at_time(trial, t0 + u * duration, cursor));
    } else {
      const double pos = u * static_cast<double>(n - 1);
      const auto i = static_cast<std::size_t>(std::floor(pos));
      out.push_back(i + 1 < n
                        ? lerp(trial.joints[i], trial.joints[i + 1], pos - static_cast<double>(i))
                        : trial.joints[n - 1]);
    }
  }
  return out;
}

}  // namespace glovebridge::fitting
