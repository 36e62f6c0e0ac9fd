// The natural method's 1-euro smoothing of S (core/smoothing.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "glovebridge/core/smoothing.hpp"
#include "natural_test.hpp"

namespace glovebridge::core {

using namespace natural_test;

TEST(Smoothing, StillHandIsQuietAndAStepIsFollowed) {
  model::ModelSpec spec;
  spec.smooth = {true, 75.0, 1.0, 0.2, 1.0};
  spec.motions.resize(1);
  spec.motions[0].name = "m";
  spec.motions[0].trajectory = {{0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}};
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  const core::Smoothing& p = res.model.smooth;
  core::NaturalState st;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 2.0);
  double raw_sq = 0, out_sq = 0, prev_raw = 0, prev_out = 0;
  for (int k = 0; k < 600; ++k) {
    core::Sensors s{};
    for (auto& v : s) v = q(100 + noise(rng));
    const double raw = core::to_double(s[1]);
    core::smooth_sensors(p, st, s);
    st.primed = true;
    const double out = core::to_double(s[1]);
    if (k > 50) {
      raw_sq += (raw - prev_raw) * (raw - prev_raw);
      out_sq += (out - prev_out) * (out - prev_out);
    }
    prev_raw = raw;
    prev_out = out;
  }
  EXPECT_LT(std::sqrt(out_sq / 549), 0.25 * std::sqrt(raw_sq / 549));
  // A 60-degree movement: 90 % covered within 3 frames.
  int frames = 0;
  double out = 0;
  while (frames < 20) {
    core::Sensors s{};
    for (auto& v : s) v = q(160);
    core::smooth_sensors(p, st, s);
    out = core::to_double(s[1]);
    ++frames;
    if (out >= 100 + 0.9 * 60) break;
  }
  EXPECT_LE(frames, 3) << "reached " << out;
}

}  // namespace glovebridge::core
