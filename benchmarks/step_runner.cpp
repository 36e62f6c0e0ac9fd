// Runs N estimator steps for callgrind: benchmarks/callgrind_step.sh counts the
// instructions spent inside Estimator::step and divides by N.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/model/compile.hpp"
#include "step_inputs.hpp"
#include "test_models.hpp"  // tests/core: the same model generator as the tests

using namespace glovebridge;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int motions = argc > 2 ? std::atoi(argv[2]) : 3;
  const int points = argc > 3 ? std::atoi(argv[3]) : 32;
  const bool clamp = argc > 4 && std::string(argv[4]) == "clamp";
  const bool hand = argc > 5 && std::string(argv[5]) == "hand";
  // "natural": the natural method (joint maps, motion filter, smoothing) on the
  // same trajectories; anything else: the paper's method.
  const bool natural = argc > 6 && std::string(argv[6]) == "natural";
  auto spec = test_models::curved_model(motions, points, 2);
  spec.clamp_cubics = clamp;
  if (natural) {
    spec = test_models::natural_variant(spec, 2);
    // The dearest path: the shipped filter settings with the open-hand reset,
    // and square terms in every map (as a personal model has them).
    spec.mix = {400.0, 0.9999, 0.15};
    for (auto& m : spec.motions)
      for (auto& row : m.map.w2) row.fill(0.5);
  }
  const auto res = model::compile(spec);
  if (!res.ok()) {
    std::fprintf(stderr, "%s\n", res.errors.front().c_str());
    return 1;
  }
  core::Estimator est(res.model);
  // Drawn before the collection starts: only Estimator::step is counted.
  const auto inputs =
      bench::step_inputs(spec, hand ? bench::Inputs::hand : bench::Inputs::uniform, n);
  core::Output out;
  long checksum = 0;
  for (const auto& in : inputs) {
    est.step(in, out);
    checksum += out.angle[4].raw;
  }
  std::printf("%d steps, checksum %ld\n", n, checksum);
  return 0;
}
