#include "glovebridge/sim/sensor_model.hpp"

#include <algorithm>
#include <cmath>

#include "glovebridge/model/eq4.hpp"

namespace glovebridge::sim {

SensorVector sensors_from_joints(const JointVector& j) {
  // Flat slots per finger: 0 = joint 3, 1 = joint 2, 2 = joint 1. Fingers: the
  // sensor spans MCP (slot 0) and PIP (slot 1). Thumb: MCP (slot 1) and IP (slot 2).
  SensorVector s{};
  s[0] = j[1] + j[2];
  for (int f = 1; f < model::kFingers; ++f) s[f] = j[f * 3 + 0] + j[f * 3 + 1];
  return s;
}

CountVector counts_from_sensors(const model::Calibration& cal, const SensorVector& s) {
  CountVector c{};
  for (int f = 0; f < model::kFingers; ++f) c[f] = model::eq4_count(cal, f, s[f]);
  return c;
}

SensorVector apply_noise(const SensorVector& s, const SensorNoise& noise, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  SensorVector out{};
  for (int f = 0; f < model::kFingers; ++f) {
    out[f] = s[f] * (1.0 + noise.gain_error[f]) + noise.offset_error[f];
    if (noise.sigma_deg > 0) out[f] += noise.sigma_deg * gauss(rng);
  }
  return out;
}

}  // namespace glovebridge::sim
