#pragma once
// The simulated 5-sensor glove (../shared/data/README.md): each bend sensor lies
// over a finger's MCP and PIP joints (thumb: MCP and IP), so its normalised
// output is S = mcp + pip (thumb mcp + ip). Raw counts come from inverting eq. 4
// with the model's calibration, rounded and clamped to 12 bits like a real ADC.
#include <array>
#include <cstdint>
#include <random>

#include "glovebridge/model/model_spec.hpp"
#include "glovebridge/sim/joint_csv.hpp"

namespace glovebridge::sim {

using SensorVector = std::array<double, model::kFingers>;
using CountVector = std::array<std::uint16_t, model::kFingers>;

// S for each finger from the 15 joints (flat order of model::kJointNames).
SensorVector sensors_from_joints(const JointVector& joints);

// Raw counts whose eq. 4 value is S (rounded, clamped to 0..4095).
CountVector counts_from_sensors(const model::Calibration& cal, const SensorVector& s);

// Sensor imperfections a test or an evaluation may add: Gaussian noise in
// degrees on S, and a per-finger gain and offset error (a glove that was
// calibrated a little wrong).
struct SensorNoise {
  double sigma_deg = 0.0;
  std::array<double, model::kFingers> gain_error{};    // relative, 0.05 = +5 %
  std::array<double, model::kFingers> offset_error{};  // degrees
};

SensorVector apply_noise(const SensorVector& s, const SensorNoise& noise, std::mt19937_64& rng);

}  // namespace glovebridge::sim
