// Runs N estimator steps for callgrind: benchmarks/callgrind_step.sh counts the
// instructions spent inside Estimator::step and divides by N.
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/model/compile.hpp"
#include "test_models.hpp"  // tests/core: the same model generator as the tests

using namespace glovebridge;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int motions = argc > 2 ? std::atoi(argv[2]) : 3;
  const int points = argc > 3 ? std::atoi(argv[3]) : 32;
  const bool clamp = argc > 4 && std::string(argv[4]) == "clamp";
  // "uniform": counts drawn over the whole 12-bit range (mostly far from every
  // trajectory: the search prunes least). "hand": poses near the motions'
  // trajectories, as a real hand mostly is, 3 degrees of scatter.
  const bool hand = argc > 5 && std::string(argv[5]) == "hand";
  // "natural": the natural method (joint maps, motion filter, smoothing) on the
  // same trajectories; anything else: the paper's method.
  const bool natural = argc > 6 && std::string(argv[6]) == "natural";
  auto spec = test_models::curved_model(motions, points, 2);
  spec.clamp_cubics = clamp;
  if (natural) spec = test_models::natural_variant(spec, 2);
  const auto res = model::compile(spec);
  if (!res.ok()) {
    std::fprintf(stderr, "%s\n", res.errors.front().c_str());
    return 1;
  }
  core::Estimator est(res.model);
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> c(0, 4095);
  std::normal_distribution<double> scatter(0.0, 3.0);
  core::Output out;
  long checksum = 0;
  for (int i = 0; i < n; ++i) {
    core::Counts in{};
    if (hand) {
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
    est.step(in, out);
    checksum += out.angle[4].raw;
  }
  std::printf("%d steps, checksum %ld\n", n, checksum);
  return 0;
}
