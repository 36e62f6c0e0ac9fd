#pragma once
// A user calibration of the key motions from the glove alone: the user
// performs each of the model's motions once, its raw counts are captured (the
// board's button flow, or `glovectl capture`), turned into S by eq. 4 and
// resampled by normalised time to the motion's trajectory points. Only the
// trajectories change: the joint maps, ranges and filter stay the model's, so
// this is exactly what `glovectl fit --calibration-capture` makes of the same
// captures from the same population (issue 15; docs/PERSONAL_MODEL.md).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::model {

using SensorRow = std::array<double, kFingers>;  // S per finger, degrees

// Eq. 4 as the core computes it, in double (eq4_sensor): counts above the
// 12-bit range held at kMaxCount, S saturated at the sensor limit.
SensorRow sensors_from_counts(const Calibration& cal,
                              const std::array<std::uint16_t, kFingers>& counts);

// The rows at `points` instants of normalised time, first row to last, linear
// between rows (by row index when the rows span no time). Throws
// std::invalid_argument with fewer than 2 rows or points, or when t and s
// differ in length.
std::vector<SensorRow> resample_by_time(const std::vector<double>& t_s,
                                        const std::vector<SensorRow>& s, int points);

// One key motion as the glove read it.
struct MotionCapture {
  std::string motion;               // the model's motion name, MOTION or MOTION/VARIANT
  std::vector<std::uint64_t> t_us;  // monotonic, one per frame
  std::vector<std::array<std::uint16_t, kFingers>> counts;
};

// `spec` with `cal` as its eq. 4 calibration and each captured motion's
// trajectory replaced by its capture (through `cal`, at the point count the
// motion has). Throws std::invalid_argument naming the motion when a capture
// names none of the model's motions, has fewer than 2 frames, or time runs
// backwards in it.
ModelSpec with_user_motions(ModelSpec spec, const Calibration& cal,
                            const std::vector<MotionCapture>& captures);

}  // namespace glovebridge::model
