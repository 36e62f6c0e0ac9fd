#pragma once
// Eq. 4 of METHOD.md: per finger, S = gain * counts + offset, fitted by least
// squares through readings taken with the MCP joint held at known angles (0, 30,
// 60, 90 degrees) and the PIP joint straight. The result has the shape of
// model::Calibration (firmware/model/include/glovebridge/model/model_spec.hpp) so
// the lead can drop it into a model file; until then it is stored on its own.
#include <array>
#include <string>
#include <vector>

#include "glovebridge/hal/raw_frame.hpp"

namespace glovebridge::calibration {

// The frames come from the HAL (a glove source); a calibration is per finger.
using hal::kFingers;
using hal::RawFrame;

struct CalibrationPoint {
  double angle_deg = 0;                   // the MCP angle held
  std::array<double, kFingers> counts{};  // mean reading at that angle
};

struct CalibrationResult {
  std::array<double, kFingers> gain{};     // degrees per count
  std::array<double, kFingers> offset{};   // degrees
  std::array<double, kFingers> rms_deg{};  // residual of the line, per finger
  std::vector<CalibrationPoint> points;    // what it was fitted from
  std::array<double, kFingers> grip{};     // mean reading in the closing grip (for the range)
  bool has_grip = false;
};

// model::fit_eq4 (the one eq. 4 fit): throws std::invalid_argument naming the
// finger when the fit is impossible: fewer than two distinct angles, or a
// sensor that did not move (< `min_span` counts between its lowest and highest
// reading).
CalibrationResult fit_calibration(const std::vector<CalibrationPoint>& points,
                                  double min_span = 20.0);

// Writes `result` as JSON to `path` atomically: a temporary file in the same
// folder, fsync, rename over the target, fsync the folder. A crash leaves either
// the old file or the new one, never half of one. Throws std::runtime_error.
void save_calibration(const CalibrationResult& result, const std::string& path);
CalibrationResult load_calibration(const std::string& path);

// The readings alone as the CSV `glovectl calibrate --readings` takes
// (mcp_deg,thumb,index,middle,ring,little), also written atomically, so the
// fitting tool can put the calibration into a model file.
void save_calibration_readings(const CalibrationResult& result, const std::string& path);

}  // namespace glovebridge::calibration
