#include "glovebridge/evaluation/user_range.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "glovebridge/fitting/resample.hpp"
#include "glovebridge/sim/sensor_model.hpp"

namespace glovebridge::evaluation {
namespace {

constexpr double kLowPercentile = 0.05;
constexpr double kHighPercentile = 0.95;
constexpr double kMinSpanDeg = 5.0;

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double x = p * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(x);
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (x - static_cast<double>(i)) * (v[j] - v[i]);
}

}  // namespace

std::string person_of(const fitting::TrialData& t) {
  if (!t.subject.empty()) return t.subject;
  const std::string file = t.origin.substr(0, t.origin.rfind(':'));
  // The first "su" followed by digits (graspdb14's "...-grasp-su03.csv"). No
  // std::regex: GCC 12's <regex> warns falsely under the sanitizers.
  for (std::size_t at = file.find("su"); at != std::string::npos; at = file.find("su", at + 1)) {
    std::size_t end = at + 2;
    while (end < file.size() && std::isdigit(static_cast<unsigned char>(file[end]))) ++end;
    if (end > at + 2) return file.substr(at, end - at);
  }
  return file;
}

SensorSpan span_of(const fitting::TrialData& raw, double seconds, double rate_hz) {
  const fitting::TrialData trial = fitting::resample_uniform(raw, rate_hz);
  std::array<std::vector<double>, model::kFingers> s;
  const double t0 = trial.t.front();
  for (std::size_t k = 0; k < trial.t.size() && trial.t[k] - t0 <= seconds; ++k) {
    const sim::SensorVector v = sim::sensors_from_joints(trial.joints[k]);
    for (std::size_t f = 0; f < v.size(); ++f) s[f].push_back(v[f]);
  }
  SensorSpan span;
  for (std::size_t f = 0; f < s.size(); ++f) {
    span.low[f] = percentile(s[f], kLowPercentile);
    span.high[f] = percentile(s[f], kHighPercentile);
  }
  return span;
}

SensorSpan population_span(const std::vector<fitting::TrialData>& trials, double seconds,
                           double rate_hz) {
  SensorSpan mean;
  for (const fitting::TrialData& t : trials) {
    const SensorSpan one = span_of(t, seconds, rate_hz);
    for (std::size_t f = 0; f < mean.low.size(); ++f) {
      mean.low[f] += one.low[f] / static_cast<double>(trials.size());
      mean.high[f] += one.high[f] / static_cast<double>(trials.size());
    }
  }
  return mean;
}

SensorCorrection correction(const SensorSpan& user, const SensorSpan& target, bool with_gain) {
  SensorCorrection c;
  for (std::size_t f = 0; f < c.gain.size(); ++f) {
    // The gain is measured only when asked: the span of one grasp depends on
    // the object as much as on the glove (west-hogan-r2g's first trials span
    // 30 to 200 degrees on one finger), and matching it made every method
    // worse on graspdb14 (docs/ACCURACY.md, "Across labs").
    const double span = user.high[f] - user.low[f];
    c.gain[f] = with_gain && span >= kMinSpanDeg
                    ? std::clamp((target.high[f] - target.low[f]) / span, 0.5, 2.0)
                    : 1.0;
    c.offset[f] = target.low[f] - c.gain[f] * user.low[f];
  }
  return c;
}

std::map<std::string, SensorCorrection> user_corrections(
    const std::vector<fitting::TrialData>& test, const SensorSpan& target, double seconds,
    double rate_hz, bool with_gain) {
  std::map<std::string, SensorCorrection> out;
  for (const fitting::TrialData& t : test) {
    const std::string who = person_of(t);
    if (out.count(who) == 0) out[who] = correction(span_of(t, seconds, rate_hz), target, with_gain);
  }
  return out;
}

}  // namespace glovebridge::evaluation
