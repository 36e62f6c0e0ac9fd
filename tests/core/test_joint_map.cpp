// The natural method's joint maps (core/joint_map.cpp): affine in S with
// optional square terms, shared by a key motion's variants.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/core/joint_map.hpp"
#include "natural_test.hpp"

namespace glovebridge::core {

using namespace natural_test;

TEST(JointMap, SquareTermsAddToTheAffineMap) {
  // angle_j = 10 + j * (S_index / 100)^2 - 0.5 (S_little / 100)^2, nothing else.
  auto spec = natural_model(1, -100, 300);
  for (int j = 0; j < model::kJoints; ++j) {
    spec.motions[0].map.w[j] = {};
    spec.motions[0].map.bias[j] = 10;
    spec.motions[0].map.w2[j] = {0, static_cast<double>(j), 0, 0, -0.5};
  }
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  core::Estimator est(res.model);
  core::Output out;
  for (const core::Counts& c :
       {core::Counts{2000, 3000, 100, 900, 4000}, core::Counts{0, 500, 2600, 1200, 50}}) {
    est.step(c, out);
    const double si = core::to_double(out.s[1]) / 100, sl = core::to_double(out.s[4]) / 100;
    for (int j = 0; j < model::kJoints; ++j)
      EXPECT_NEAR(core::to_double(out.angle[j]), 10 + j * si * si - 0.5 * sl * sl, 2e-3) << j;
  }
}

TEST(JointMap, VariantsShareAMapAndTheBlendIsTheSame) {
  // Motions 0 and 1 (variants of one key motion) have the same map, motion 2
  // its own: compiled, two maps. The same model with the shared map stored
  // twice (as before maps were shared) gives every output bit for bit.
  auto spec = natural_model(3, -60, 200);
  spec.motions[0].name = "grip/box";
  spec.motions[1].name = "grip/can";
  spec.motions[2].name = "pinch";
  for (int j = 0; j < model::kJoints; ++j) {
    spec.motions[0].map.bias[j] = 3 + 0.25 * j;
    spec.motions[0].map.w[j] = {0.3, -0.2, 0.45, 0.1 * (j % 3), 0.05};
    spec.motions[2].map.bias[j] = -4 + j;
    spec.motions[2].map.w[j] = {0.1, 0.5, -0.1, 0.2, 0.3 - 0.02 * j};
  }
  spec.motions[1].map = spec.motions[0].map;
  spec.mix = {100.0, 0.999, 0.0};
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok()) << res.errors.front();
  const core::Model& shared = res.model;
  ASSERT_EQ(shared.map_count, 2);
  EXPECT_EQ(shared.map_of[0], 0);
  EXPECT_EQ(shared.map_of[1], 0);
  EXPECT_EQ(shared.map_of[2], 1);
  core::Model twice = shared;
  twice.map_count = 3;
  twice.map[2] = shared.map[1];
  twice.map[1] = shared.map[0];
  twice.map_of = {0, 1, 2};
  core::Estimator a(shared), b(twice);
  core::Output oa, ob;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> count(0, 4095);
  for (int frame = 0; frame < 3000; ++frame) {
    core::Counts c{};
    for (auto& v : c) v = static_cast<std::uint16_t>(count(rng));
    a.step(c, oa);
    b.step(c, ob);
    for (int j = 0; j < model::kJoints; ++j) ASSERT_EQ(oa.angle[j].raw, ob.angle[j].raw) << frame;
    for (int p = 0; p < 3; ++p) ASSERT_EQ(oa.ratio[p].raw, ob.ratio[p].raw) << frame;
  }
}

}  // namespace glovebridge::core
