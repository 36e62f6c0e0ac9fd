#pragma once
// The raw counts the step benchmarks feed the estimator (bench_estimator and,
// for callgrind, step_runner), so that both measure the same inputs.
// "uniform": counts drawn over the whole 12-bit range (mostly far from every
// trajectory: the distance search prunes least). "hand": poses near the
// motions' trajectories, as a real hand mostly is, with 3 degrees of scatter.
#include <random>
#include <vector>

#include "glovebridge/core/normalise.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::bench {

enum class Inputs { uniform, hand };

inline std::vector<core::Counts> step_inputs(const model::ModelSpec& spec, Inputs kind, int n) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> c(0, 4095);
  std::normal_distribution<double> scatter(0.0, 3.0);
  std::vector<core::Counts> v(static_cast<std::size_t>(n));
  for (auto& in : v) {
    if (kind == Inputs::hand) {
      const auto& m = spec.motions[static_cast<std::size_t>(c(rng)) % spec.motions.size()];
      const auto& p = m.trajectory[static_cast<std::size_t>(c(rng)) % m.trajectory.size()];
      for (int f = 0; f < 5; ++f) {
        const double raw =
            (p[f] + scatter(rng) - spec.calibration.offset[f]) / spec.calibration.gain[f];
        in[f] = static_cast<std::uint16_t>(raw < 0 ? 0 : (raw > 4095 ? 4095 : raw));
      }
    } else {
      for (auto& k : in) k = static_cast<std::uint16_t>(c(rng));
    }
  }
  return v;
}

}  // namespace glovebridge::bench
