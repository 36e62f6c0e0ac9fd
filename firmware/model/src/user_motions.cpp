#include "glovebridge/model/user_motions.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "glovebridge/model/eq4.hpp"

namespace glovebridge::model {
namespace {

// S at normalised time u in [0, 1], linear between rows (rows by index when
// the recording has no duration).
SensorRow at(const std::vector<double>& t, const std::vector<SensorRow>& s, double u) {
  const std::size_t n = s.size();
  const double t0 = t.front(), duration = t.back() - t0;
  double pos = 0;
  if (duration > 0) {
    const double x = t0 + u * duration;
    const auto it = std::upper_bound(t.begin(), t.end(), x);
    const std::size_t i = it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin()) - 1;
    if (i + 1 >= n) return s[n - 1];
    const double span = t[i + 1] - t[i];
    pos = static_cast<double>(i) + (span > 0 ? (x - t[i]) / span : 0.0);
  } else {
    pos = u * static_cast<double>(n - 1);
  }
  const auto i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= n) return s[n - 1];
  const double w = pos - static_cast<double>(i);
  SensorRow r{};
  for (std::size_t f = 0; f < r.size(); ++f) r[f] = (1 - w) * s[i][f] + w * s[i + 1][f];
  return r;
}

}  // namespace

SensorRow sensors_from_counts(const Calibration& cal,
                              const std::array<std::uint16_t, kFingers>& counts) {
  SensorRow s{};
  for (std::size_t f = 0; f < s.size(); ++f) {
    s[f] = eq4_sensor(cal, static_cast<int>(f), counts[f]);
  }
  return s;
}

std::vector<SensorRow> resample_by_time(const std::vector<double>& t_s,
                                        const std::vector<SensorRow>& s, int points) {
  if (points < 2) throw std::invalid_argument("a trajectory needs at least 2 points");
  if (s.size() < 2 || t_s.size() != s.size())
    throw std::invalid_argument("a recording needs at least 2 rows, each with its time");
  std::vector<SensorRow> out(static_cast<std::size_t>(points));
  for (int k = 0; k < points; ++k)
    out[static_cast<std::size_t>(k)] = at(t_s, s, static_cast<double>(k) / (points - 1));
  return out;
}

ModelSpec with_user_motions(ModelSpec spec, const Calibration& cal,
                            const std::vector<MotionCapture>& captures) {
  spec.calibration = cal;
  for (const MotionCapture& c : captures) {
    auto m = std::find_if(spec.motions.begin(), spec.motions.end(),
                          [&](const Motion& x) { return x.name == c.motion; });
    if (m == spec.motions.end())
      throw std::invalid_argument("capture of '" + c.motion + "': not one of the model's motions");
    if (c.counts.size() < 2 || c.t_us.size() != c.counts.size())
      throw std::invalid_argument("capture of '" + c.motion +
                                  "': " + std::to_string(c.counts.size()) +
                                  " frames, at least 2 with their times are needed");
    std::vector<double> t;
    std::vector<SensorRow> s;
    t.reserve(c.t_us.size());
    s.reserve(c.counts.size());
    for (std::size_t i = 0; i < c.counts.size(); ++i) {
      if (i > 0 && c.t_us[i] < c.t_us[i - 1])
        throw std::invalid_argument("capture of '" + c.motion + "': time goes backwards at frame " +
                                    std::to_string(i + 1));
      t.push_back(static_cast<double>(c.t_us[i]) * 1e-6);
      s.push_back(sensors_from_counts(cal, c.counts[i]));
    }
    const int points = m->trajectory.size() >= 2 ? static_cast<int>(m->trajectory.size()) : 32;
    m->trajectory = resample_by_time(t, s, points);
  }
  return spec;
}

}  // namespace glovebridge::model
