// One estimator step, fixed point against the double reference, on a model of
// 3 motions x 32 points with genuinely cubic joint curves (docs/PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/model/compile.hpp"
#include "glovebridge/reference/reference_estimator.hpp"
#include "test_models.hpp"  // tests/core: the same model generator as the tests

using namespace glovebridge;

namespace {

std::vector<core::Counts> inputs() {
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> c(0, 4095);
  std::vector<core::Counts> v(1024);
  for (auto& x : v)
    for (auto& k : x) k = static_cast<std::uint16_t>(c(rng));
  return v;
}

model::ModelSpec spec_for(int clamp) {
  auto spec = test_models::curved_model(3, 32, 2);
  spec.clamp_cubics = clamp != 0;
  return spec;
}

void BM_FixedStep(benchmark::State& state) {
  const auto spec = spec_for(static_cast<int>(state.range(0)));
  const auto res = model::compile(spec);
  core::Estimator est(res.model);
  const auto in = inputs();
  core::Output out;
  std::size_t i = 0;
  for (auto _ : state) {
    est.step(in[i++ & 1023], out);
    benchmark::DoNotOptimize(out);
  }
}

void BM_DoubleStep(benchmark::State& state) {
  const auto spec = spec_for(static_cast<int>(state.range(0)));
  const auto in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    auto out = reference::estimate(spec, in[i++ & 1023]);
    benchmark::DoNotOptimize(out);
  }
}

}  // namespace

BENCHMARK(BM_FixedStep)->Arg(0)->Arg(1)->ArgName("clamp");
BENCHMARK(BM_DoubleStep)->Arg(0)->Arg(1)->ArgName("clamp");
BENCHMARK_MAIN();
