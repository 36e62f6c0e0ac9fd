#include "glovebridge/model/eq4_fit.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace glovebridge::model {

Eq4Fit fit_eq4(const std::vector<Eq4Point>& points, double min_span_counts) {
  std::set<double> angles;
  for (const auto& p : points) angles.insert(p.angle_deg);
  if (angles.size() < 2)
    throw std::invalid_argument(
        "calibration needs readings at two or more different MCP angles (0, 30, 60, 90)");
  Eq4Fit fit;
  fit.angles.assign(angles.begin(), angles.end());
  const double n = static_cast<double>(points.size());
  for (std::size_t i = 0; i < static_cast<std::size_t>(kFingers); ++i) {
    double mc = 0, ma = 0, lo = points.front().counts[i], hi = lo;
    for (const auto& p : points) {
      mc += p.counts[i];
      ma += p.angle_deg;
      lo = std::min(lo, p.counts[i]);
      hi = std::max(hi, p.counts[i]);
    }
    mc /= n;
    ma /= n;
    if (hi - lo < min_span_counts)
      throw std::invalid_argument(std::string(kFingerNames[i]) + ": the sensor moved only " +
                                  std::to_string(static_cast<int>(hi - lo)) +
                                  " counts over the poses; is it connected and on the finger?");
    // Least squares of angle on counts, about the means (the angle is what was
    // set, the count what was read).
    double sxy = 0, sxx = 0;
    for (const auto& p : points) {
      sxy += (p.counts[i] - mc) * (p.angle_deg - ma);
      sxx += (p.counts[i] - mc) * (p.counts[i] - mc);
    }
    fit.calibration.gain[i] = sxy / sxx;
    fit.calibration.offset[i] = ma - fit.calibration.gain[i] * mc;
    double ss = 0;
    for (const auto& p : points) {
      const double e =
          fit.calibration.gain[i] * p.counts[i] + fit.calibration.offset[i] - p.angle_deg;
      ss += e * e;
    }
    fit.residual_rms_deg[i] = std::sqrt(ss / n);
  }
  return fit;
}

}  // namespace glovebridge::model
