// A whole estimator step allocates nothing: every global operator new in this
// test binary is counted (tests/support/counting_new), and the count must not move across many
// steps.
#include <gtest/gtest.h>

#include "counting_new.hpp"
#include "glovebridge/core/estimator.hpp"
#include "glovebridge/model/compile.hpp"
#include "test_models.hpp"

namespace glovebridge::core {

TEST(Allocations, CounterSeesAllocations) {
  const long before = glovebridge::testing::allocations_so_far();
  glovebridge::testing::allocate_a_probe();  // the counter itself must work
  EXPECT_EQ(glovebridge::testing::allocations_so_far() - before, 1);
}

TEST(Allocations, EstimatorStepAllocatesNothing) {
  for (auto method : {model::Method::mixed, model::Method::baseline}) {
    auto spec = test_models::curved_model(8, 64, 1);
    spec.method = method;
    spec.clamp_cubics = true;
    auto res = model::compile(spec);
    ASSERT_TRUE(res.ok());
    core::Estimator est(res.model);
    core::Output out;
    core::Counts c{};
    const long before = glovebridge::testing::allocations_so_far();
    for (int i = 0; i < 10000; ++i) {
      for (int f = 0; f < 5; ++f) c[f] = static_cast<std::uint16_t>((i * 37 + f * 811) % 4096);
      est.step(c, out);
    }
    EXPECT_EQ(glovebridge::testing::allocations_so_far() - before, 0);
  }
}

}  // namespace glovebridge::core
