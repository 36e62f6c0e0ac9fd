// Fixed point against the double reference: at most 0.05 degrees per joint and
// 0.002 per ratio, on at least 100,000 frames (random counts across the full
// 12-bit range, and frames simulated from the real recordings when present).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/model/compile.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/reference/reference_estimator.hpp"
#include "glovebridge/sim/joint_csv.hpp"
#include "glovebridge/sim/sensor_model.hpp"
#include "test_models.hpp"

using namespace glovebridge;

namespace {

constexpr double kAngleTolDeg = 0.05;
constexpr double kRatioTol = 0.002;

struct Worst {
  double angle = 0, ratio = 0;
  long frames = 0;
};

void compare(const model::ModelSpec& spec, const core::Estimator& est, const core::Counts& c,
             Worst& w) {
  core::Output out;
  est.step(c, out);
  const auto ref = reference::estimate(spec, c);
  ASSERT_EQ(out.motion_count, ref.motion_count);
  for (int j = 0; j < model::kJoints; ++j) {
    const double e = std::fabs(out.angle[j].raw / 65536.0 - ref.angle_deg[j]);
    w.angle = std::max(w.angle, e);
    ASSERT_LE(e, kAngleTolDeg) << "joint " << model::kJointNames[j] << " counts " << c[0] << ","
                               << c[1] << "," << c[2] << "," << c[3] << "," << c[4];
  }
  for (int p = 0; p < ref.motion_count; ++p) {
    const double e = std::fabs(out.ratio[p].raw / 65536.0 - ref.ratio[p]);
    w.ratio = std::max(w.ratio, e);
    ASSERT_LE(e, kRatioTol) << "ratio " << p;
  }
  ++w.frames;
}

void random_frames(const model::ModelSpec& spec, int n, unsigned seed, Worst& w) {
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok()) << res.errors.front();
  core::Estimator est(res.model);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> c(0, 4095);
  for (int i = 0; i < n; ++i) {
    core::Counts counts{};
    for (auto& v : counts) v = static_cast<std::uint16_t>(c(rng));
    compare(spec, est, counts, w);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

}  // namespace

TEST(ReferenceMatch, RandomFramesAcrossTheFullRange) {
  Worst w;
  // The shipped model, and curved cubic models in every mode of the mix.
  random_frames(model::default_model(), 30000, 1, w);
  for (unsigned seed : {2u, 3u}) {
    auto spec = test_models::curved_model(3, 32, seed);
    random_frames(spec, 15000, seed, w);
    spec.clamp_cubics = true;
    random_frames(spec, 10000, seed + 10, w);
    spec.distance = model::MixDistance::points;
    random_frames(spec, 10000, seed + 20, w);
  }
  auto big = test_models::curved_model(8, 64, 9);
  random_frames(big, 5000, 9, w);
  big.method = model::Method::baseline;
  random_frames(big, 5000, 19, w);
  std::cout << "random frames: " << w.frames << ", worst angle error " << w.angle
            << " deg, worst ratio error " << w.ratio << "\n";
  EXPECT_GE(w.frames, 100000);
}

TEST(ReferenceMatch, FramesSimulatedFromRecordings) {
  if (!std::filesystem::is_directory(GLOVEBRIDGE_DATA_DIR))
    GTEST_SKIP() << "no recordings at " << GLOVEBRIDGE_DATA_DIR;
  const auto recs = sim::read_recordings(GLOVEBRIDGE_DATA_DIR);
  Worst w;
  for (int variant = 0; variant < 2; ++variant) {
    model::ModelSpec spec =
        variant == 0 ? model::default_model() : test_models::curved_model(3, 32, 4);
    const auto res = model::compile(spec);
    ASSERT_TRUE(res.ok());
    core::Estimator est(res.model);
    for (const auto& rec : recs)
      for (const auto& trial : rec.trials)
        for (std::size_t i = 0; i < trial.joints.size(); i += 3) {
          const auto s = sim::sensors_from_joints(trial.joints[i]);
          compare(spec, est, sim::counts_from_sensors(spec.calibration, s), w);
          if (HasFatalFailure()) return;
        }
  }
  std::cout << "recorded frames: " << w.frames << ", worst angle error " << w.angle
            << " deg, worst ratio error " << w.ratio << "\n";
  EXPECT_GE(w.frames, 100000);
}
