// The bridge (glovebridge --method) and evaluation (glovectl eval --method)
// turn a method name into a model through one function; this runs both paths
// on the same model for every bridge method and compares the outputs bit for
// bit. The model has a fitted DIP coupling (as `glovectl fit --dip fit` makes),
// where the two paths once differed for `paper`.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/evaluation/methods.hpp"
#include "glovebridge/model/compile.hpp"
#include "glovebridge/model/default_model.hpp"
#include "method_option.hpp"

namespace glovebridge {
namespace {

model::ModelSpec fitted_dip_model() {
  model::ModelSpec spec = model::default_model();
  for (int f = 0; f < model::kFingers; ++f) {
    spec.dip.ratio[static_cast<std::size_t>(f)] = 0.5 + 0.05 * f;
    spec.dip.offset[static_cast<std::size_t>(f)] = 1.5 - 0.5 * f;
  }
  return spec;
}

// The bridge's --method list is model::method_overrides() less equal-split, no
// longer a list of its own: the same four names in the same order as before.
TEST(MethodOverride, TheBridgeOffersTheModelsMethodsButEqualSplit) {
  EXPECT_EQ(bridge::method_names(),
            (std::vector<std::string>{"default", "paper", "paper-points", "baseline"}));
  for (const auto m : model::method_overrides())
    EXPECT_EQ(model::parse_method_override(model::method_override_name(m)), m);
  model::ModelSpec spec = model::default_model();
  try {
    bridge::apply_method("equal-split", spec);
    FAIL() << "equal-split ran on the bridge";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown method 'equal-split'");
  }
}

TEST(MethodOverride, BridgeAndEvalRunTheSameMathsForEveryMethod) {
  const model::ModelSpec stored = fitted_dip_model();
  for (const std::string& name : bridge::method_names()) {
    SCOPED_TRACE(name);
    model::ModelSpec bridge_spec = stored;  // what glovebridge --method runs
    bridge::apply_method(name, bridge_spec);
    const auto method = evaluation::parse_method(name);
    ASSERT_TRUE(method.has_value());
    const auto compiled = model::compile(bridge_spec);
    ASSERT_TRUE(compiled.ok());
    core::Estimator bridge_est(compiled.model);
    auto eval_est = evaluation::make_core_estimator(evaluation::spec_for(*method, stored));

    std::mt19937 rng(7);
    std::uniform_int_distribution<int> count(0, 4095);
    int differing = 0;
    for (int k = 0; k < 500; ++k) {
      core::Counts c{};
      for (auto& v : c) v = static_cast<std::uint16_t>(count(rng));
      core::Output o;
      bridge_est.step(c, o);
      evaluation::Prediction p;
      eval_est->step(c, p);
      for (std::size_t j = 0; j < p.angle.size(); ++j)
        differing += p.angle[j] != core::to_double(o.angle[j]) ? 1 : 0;  // exact: 16 fraction bits
      ASSERT_EQ(p.motion_count, o.motion_count);
    }
    EXPECT_EQ(differing, 0);
  }
}

TEST(MethodOverride, PaperResetsAFittedDipCouplingToEquationThree) {
  model::ModelSpec spec = fitted_dip_model();
  bridge::apply_method("paper", spec);
  for (int f = 0; f < model::kFingers; ++f) {
    EXPECT_DOUBLE_EQ(spec.dip.ratio[static_cast<std::size_t>(f)], 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(spec.dip.offset[static_cast<std::size_t>(f)], 0.0);
  }
  EXPECT_THROW(bridge::apply_method("equal-split", spec), std::invalid_argument);
  EXPECT_THROW(bridge::apply_method("cubic", spec), std::invalid_argument);
}

}  // namespace
}  // namespace glovebridge
