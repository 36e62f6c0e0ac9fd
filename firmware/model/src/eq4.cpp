#include "glovebridge/model/eq4.hpp"

#include <algorithm>
#include <cmath>

#include "glovebridge/core/model.hpp"

namespace glovebridge::model {

double eq4_sensor(const Calibration& cal, int f, double count) {
  const double lim = core::kSensorLimitDeg;
  const double c = std::min<double>(count, core::kMaxCount);
  return std::clamp(cal.gain[f] * c + cal.offset[f], -lim, lim);
}

std::uint16_t eq4_count(const Calibration& cal, int f, double s) {
  if (cal.gain[f] == 0.0) return 0;
  const double raw = (s - cal.offset[f]) / cal.gain[f];
  if (std::isnan(raw)) return 0;  // s itself was no number
  return static_cast<std::uint16_t>(std::clamp(std::round(raw), 0.0, double(core::kMaxCount)));
}

}  // namespace glovebridge::model
