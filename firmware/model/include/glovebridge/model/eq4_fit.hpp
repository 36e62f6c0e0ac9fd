#pragma once
// Eq. 4 of METHOD.md fitted from a calibration: per finger the least-squares
// line S = gain * counts + offset through readings taken with every MCP joint
// held at known angles (0, 30, 60, 90 degrees) and the PIP joints straight.
// The one fit behind both the board's calibration (hal/inputs calibration_fit)
// and `glovectl calibrate` (host_tools/fitting calibration).
#include <array>
#include <vector>

#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::model {

// A sensor that moved less than this between its lowest and highest reading
// over the poses is dead, unplugged or off the finger: the fit refuses it
// rather than return a huge, meaningless gain.
inline constexpr double kMinSensorSpanCounts = 20.0;
// A finger further than this (RMS degrees) off its line is worth a warning:
// the poses were not held, or the sensor is not linear over the range.
inline constexpr double kWarnResidualDeg = 3.0;

struct Eq4Point {
  double angle_deg = 0;                   // the MCP angle held
  std::array<double, kFingers> counts{};  // the (mean) reading at that angle
};

struct Eq4Fit {
  Calibration calibration;
  std::array<double, kFingers> residual_rms_deg{};  // of the straight line
  std::vector<double> angles;                       // distinct angles, ascending
};

// Throws std::invalid_argument naming the finger when the line is not
// determined: fewer than two distinct angles, or a sensor that moved less than
// `min_span_counts`.
Eq4Fit fit_eq4(const std::vector<Eq4Point>& points, double min_span_counts = kMinSensorSpanCounts);

}  // namespace glovebridge::model
