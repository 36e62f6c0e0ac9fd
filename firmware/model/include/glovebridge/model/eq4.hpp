#pragma once
// METHOD.md eq. 4 both ways, in double, for the host side (the core's
// fixed-point step is core/normalise.hpp): the one spelling behind the
// reference estimator, user motions, the simulated glove, the gesture frame
// and the MCU's test cases. The fit of gain and offset is eq4_fit.hpp.
#include <cstdint>

#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::model {

// S = gain x count + offset for finger f, as the core computes it: a count
// above the 12-bit range held at kMaxCount, S saturated at +-kSensorLimitDeg.
double eq4_sensor(const Calibration& cal, int f, double count);

// The inverse: the whole count (nearest, halves away from zero) whose eq. 4
// gives s, held to 0..kMaxCount, as a glove would read it; 0 for a finger with
// no gain (an empty calibration), which has no inverse.
std::uint16_t eq4_count(const Calibration& cal, int f, double s);

}  // namespace glovebridge::model
