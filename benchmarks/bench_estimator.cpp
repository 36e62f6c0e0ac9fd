// One estimator step, fixed point against the double reference, on a model of
// 3 motions x 32 points with genuinely cubic joint curves (docs/PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/model/compile.hpp"
#include "glovebridge/reference/reference_estimator.hpp"
#include "step_inputs.hpp"
#include "test_models.hpp"  // tests/core: the same model generator as the tests

using namespace glovebridge;

namespace {

model::ModelSpec spec_for(int clamp) {
  auto spec = test_models::curved_model(3, 32, 2);
  spec.clamp_cubics = clamp != 0;
  return spec;
}

bench::Inputs kind(std::int64_t arg) {
  return arg != 0 ? bench::Inputs::hand : bench::Inputs::uniform;
}

void BM_FixedStep(benchmark::State& state) {
  const auto spec = spec_for(static_cast<int>(state.range(0)));
  const auto res = model::compile(spec);
  core::Estimator est(res.model);
  const auto in = bench::step_inputs(spec, kind(state.range(1)), 1024);
  core::Output out;
  std::size_t i = 0;
  for (auto _ : state) {
    est.step(in[i++ & 1023], out);
    benchmark::DoNotOptimize(out);
  }
}

void BM_DoubleStep(benchmark::State& state) {
  const auto spec = spec_for(static_cast<int>(state.range(0)));
  const auto in = bench::step_inputs(spec, kind(state.range(1)), 1024);
  std::size_t i = 0;
  for (auto _ : state) {
    auto out = reference::estimate(spec, in[i++ & 1023]);
    benchmark::DoNotOptimize(out);
  }
}

}  // namespace

// Arguments: clamp (0 off, 1 on), hand (0: uniform inputs, 1: hand inputs).
BENCHMARK(BM_FixedStep)->ArgsProduct({{0, 1}, {0, 1}})->ArgNames({"clamp", "hand"});
BENCHMARK(BM_DoubleStep)->ArgsProduct({{0, 1}, {0, 1}})->ArgNames({"clamp", "hand"});
BENCHMARK_MAIN();
