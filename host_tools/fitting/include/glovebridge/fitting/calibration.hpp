#pragma once
// `glovectl calibrate`: eq. 4 per finger from raw readings taken with the MCP
// joint at known angles (the paper: 0, 30, 60, 90 degrees, PIP straight).
#include <array>
#include <string>
#include <vector>

#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::fitting {

// One reading: the MCP angle every finger was held at, and the five raw counts.
struct CalibrationReading {
  double mcp_deg = 0;
  std::array<double, model::kFingers> counts{};
  int line = 0;  // 1-based line in the source file, for messages
};

// CSV with a header naming `mcp_deg` and the five fingers (`thumb index middle
// ring little`), one reading per row; other columns are ignored. Throws
// std::runtime_error "file:line:column: problem" on bad input.
std::vector<CalibrationReading> read_calibration_readings(const std::string& path);

struct CalibrationFit {
  model::Calibration calibration;
  std::array<double, model::kFingers> residual_rms_deg{};  // of the straight line
  std::vector<double> angles;                              // distinct angles seen
};

// model::fit_eq4 (the one eq. 4 fit, shared with the board's calibration):
// throws std::invalid_argument when fewer than two distinct angles were
// recorded or a finger's sensor moved less than model::kMinSensorSpanCounts.
CalibrationFit fit_calibration(const std::vector<CalibrationReading>& readings);

}  // namespace glovebridge::fitting
