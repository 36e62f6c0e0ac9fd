#pragma once
// The calibration result as the model's eq. 4 block, for code that writes model
// files (the fitting tool does the same from the readings CSV).
#include "glovebridge/calibration/calibration_fit.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::calibration {

static_assert(model::kFingers == kFingers, "the model and the frames agree on five fingers");

inline model::Calibration to_model_calibration(const CalibrationResult& r) {
  model::Calibration c;
  c.gain = r.gain;
  c.offset = r.offset;
  return c;
}

}  // namespace glovebridge::calibration
