#pragma once
// Models for the core tests, built as ModelSpecs so that the double reference
// and the fixed-point core run the very same numbers.
#include <cmath>
#include <random>

#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::test_models {

// S = counts / 16 exactly (gain 1/16 is exact in Q24), so a test can place S
// precisely on a trajectory point.
inline model::Calibration exact_calibration() {
  model::Calibration c;
  c.gain.fill(1.0 / 16);
  c.offset.fill(0.0);
  return c;
}

// Curved trajectories and genuinely cubic joint curves, so every term of
// eqs. 6-8 matters. `seed` varies the shapes.
inline model::ModelSpec curved_model(int motions, int points, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  model::ModelSpec spec;
  spec.name = "curved";
  spec.calibration.gain.fill(300.0 / 4095);
  spec.calibration.offset.fill(-30.0);
  for (int p = 0; p < motions; ++p) {
    model::Motion m;
    m.name = "m";  // appended, not "m" + to_string: GCC 12 -Wrestrict false positive at -O3
    m.name += std::to_string(p);
    std::array<double, model::kFingers> end{}, bend{};
    for (int f = 0; f < model::kFingers; ++f) {
      end[f] = 40 + 160 * u(rng);
      bend[f] = -30 + 60 * u(rng);
    }
    for (int k = 0; k < points; ++k) {
      const double t = double(k) / (points - 1);
      std::array<double, model::kFingers> pt{};
      for (int f = 0; f < model::kFingers; ++f)
        pt[f] = 5 + end[f] * t + bend[f] * std::sin(3.14159265 * t);
      m.trajectory.push_back(pt);
    }
    for (int f = 0; f < model::kFingers; ++f)
      for (int j = 0; j < model::kCubicSlots; ++j) {
        model::Cubic& c = m.cubic[f][j];
        c.c = {-5 + 10 * u(rng), 0.2 + 0.6 * u(rng), (u(rng) - 0.5) * 4e-3, (u(rng) - 0.5) * 2e-5};
        c.s_min = -10 + 20 * u(rng);
        c.s_max = 150 + 80 * u(rng);
      }
    spec.motions.push_back(m);
  }
  for (int f = 0; f < model::kFingers; ++f) {
    spec.dip.ratio[f] = 0.5 + 0.3 * u(rng);
    spec.dip.offset[f] = -2 + 4 * u(rng);
    spec.baseline.a[f] = 0.4 + 0.2 * u(rng);
    spec.baseline.b[f] = -3 + 6 * u(rng);
    spec.baseline.c[f] = 0.5 + 0.3 * u(rng);
    spec.baseline.d[f] = -1 + 2 * u(rng);
  }
  return spec;
}

// The natural method over a curved model: random joint maps, ranges that
// bite, the motion filter and the smoothing on (the shipped settings).
inline model::ModelSpec natural_variant(model::ModelSpec spec, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> w(-1.5, 1.5), b(-30, 30);
  spec.method = model::Method::natural;
  for (auto& m : spec.motions)
    for (int j = 0; j < model::kJoints; ++j) {
      m.map.bias[j] = b(rng);
      for (int f = 0; f < model::kFingers; ++f) m.map.w[j][f] = w(rng);
    }
  for (int j = 0; j < model::kJoints; ++j) {
    spec.angle_min[j] = -20 - j;
    spec.angle_max[j] = 90 + 2 * j;
  }
  spec.mix = {20.0, 0.95};
  spec.smooth = {true, 75.0, 1.0, 0.2, 1.0};
  return spec;
}

}  // namespace glovebridge::test_models
