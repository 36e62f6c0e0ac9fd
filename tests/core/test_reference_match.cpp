// Fixed point against the double reference: at most 0.05 degrees per joint and
// 0.002 per ratio, on at least 100,000 frames (random counts across the full
// 12-bit range, and frames simulated from the real recordings when present).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/core/natural.hpp"
#include "glovebridge/model/compile.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/reference/reference_estimator.hpp"
#include "glovebridge/sim/joint_csv.hpp"
#include "glovebridge/sim/sensor_model.hpp"
#include "test_models.hpp"

namespace glovebridge::core {

namespace {

constexpr double kAngleTolDeg = 0.05;
constexpr double kRatioTol = 0.002;
// S after the natural method's 1-euro filter.
constexpr double kSensorTolDeg = 0.01;

struct Worst {
  double angle = 0, ratio = 0;
  long frames = 0;
  long open_frames = 0;  // frames on which the open-hand reset restarted the belief
};

// The core and the reference step in lockstep: the natural method's filters
// carry state from frame to frame in both.
core::Output compare(core::Estimator& est, reference::Tracker& tracker, const core::Counts& c,
                     Worst& w) {
  core::Output out;
  est.step(c, out);
  const auto ref = tracker.step(c);
  if (out.motion_count != ref.motion_count) {
    ADD_FAILURE() << "motion count " << out.motion_count << " against " << ref.motion_count;
    return out;
  }
  for (int f = 0; f < model::kFingers; ++f)
    EXPECT_NEAR(core::to_double(out.s[f]), ref.s[f], kSensorTolDeg) << "S of finger " << f;
  for (int j = 0; j < model::kJoints; ++j) {
    const double e = std::fabs(core::to_double(out.angle[j]) - ref.angle_deg[j]);
    w.angle = std::max(w.angle, e);
    EXPECT_LE(e, kAngleTolDeg) << "joint " << model::kJointNames[j] << " counts " << c[0] << ","
                               << c[1] << "," << c[2] << "," << c[3] << "," << c[4];
  }
  for (int p = 0; p < ref.motion_count; ++p) {
    const double e = std::fabs(core::to_double(out.ratio[p]) - ref.ratio[p]);
    w.ratio = std::max(w.ratio, e);
    EXPECT_LE(e, kRatioTol) << "ratio " << p;
  }
  ++w.frames;
  return out;
}

// Core and reference in lockstep over n frames that `next` draws from rng.
template <typename Next>
void run_frames(const model::ModelSpec& spec, int n, unsigned seed, Worst& w, Next next) {
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok()) << res.errors.front();
  core::Estimator est(res.model);
  reference::Tracker tracker(spec);
  std::mt19937 rng(seed);
  for (int i = 0; i < n; ++i) {
    const core::Output out = compare(est, tracker, next(rng), w);
    if (::testing::Test::HasFailure()) return;
    if (core::hand_open(res.model.mix, out.s)) ++w.open_frames;
  }
}

void random_frames(const model::ModelSpec& spec, int n, unsigned seed, Worst& w) {
  std::uniform_int_distribution<int> c(0, 4095);
  run_frames(spec, n, seed, w, [&](std::mt19937& rng) {
    core::Counts counts{};
    for (auto& v : counts) v = static_cast<std::uint16_t>(c(rng));
    return counts;
  });
}

// Random poses across the full range, reached at a hand's speed: each count
// moves toward a random target by at most `step` counts a frame (150 counts is
// about 11 degrees a frame, 800 degrees per second at 75 Hz). The 1-euro
// filter's cut-off follows the speed, and on independent random frames (jumps
// of 300 degrees every 13 ms, which no hand makes) a rounding difference of
// 1e-5 degree is amplified several times a frame; on movements it decays.
void random_walk_frames(const model::ModelSpec& spec, int n, unsigned seed, Worst& w,
                        int step = 150) {
  std::uniform_int_distribution<int> c(0, 4095);
  bool started = false;
  std::array<int, model::kFingers> at{}, target{};
  run_frames(spec, n, seed, w, [&](std::mt19937& rng) {
    if (!started) {  // the first pose: where the walk starts
      for (int f = 0; f < model::kFingers; ++f) at[f] = target[f] = c(rng);
      started = true;
    }
    core::Counts counts{};
    for (int f = 0; f < model::kFingers; ++f) {
      if (at[f] == target[f]) target[f] = c(rng);
      at[f] += std::clamp(target[f] - at[f], -step, step);
      counts[f] = static_cast<std::uint16_t>(at[f]);
    }
    return counts;
  });
}

}  // namespace

TEST(ReferenceMatch, NaturalMethodFrames) {
  Worst w;
  for (unsigned seed : {5u, 6u}) {
    auto spec = test_models::natural_variant(test_models::curved_model(3, 32, seed), seed);
    random_walk_frames(spec, 10000, seed, w);
    spec.mix.sigma_deg = 0;  // inverse-distance ratios, no motion filter
    random_walk_frames(spec, 5000, seed + 10, w);
    spec.smooth.enabled = false;  // without smoothing, any frame may follow any other
    random_frames(spec, 5000, seed + 20, w);
    spec.mix.sigma_deg = 20;
    random_frames(spec, 5000, seed + 30, w);
  }
  random_walk_frames(test_models::natural_variant(test_models::curved_model(8, 64, 7), 7), 5000, 7,
                     w);
  // Square terms in every map (a personal model's), the first filter above.
  auto squares = test_models::natural_variant(test_models::curved_model(3, 32, 5), 5);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> q(-0.5, 0.5);
  for (auto& m : squares.motions)
    for (auto& row : m.map.w2)
      for (double& v : row) v = q(rng);
  random_walk_frames(squares, 5000, 9, w);
  // The shipped model with a sticky filter and the open-hand reset; the
  // radius is most of the grasp's extent, so the walk crosses it often. (Not the
  // random maps above: they disagree by 1000 degrees at the range's ends, where
  // one Q16 step of a ratio is worth 0.015 degrees, and a sticky filter holds
  // ratios between 0 and 1 there for longer than the filter above.)
  auto sticky = model::default_model();
  sticky.mix = {200.0, 0.9999, 0.9};
  Worst reset;
  random_walk_frames(sticky, 10000, 8, reset);
  EXPECT_GT(reset.open_frames, 500) << "the walk must cross the reset radius to test it";
  EXPECT_LT(reset.open_frames, 9500);
  // The same with variants (two of the four motions one key motion's): the
  // restart weights and the weighted transitions (issue 15).
  auto variants = sticky;
  variants.motions[0].name = "grip/a";
  variants.motions[2].name = "grip/b";
  random_walk_frames(variants, 10000, 11, reset);
  w.frames += reset.frames;
  w.angle = std::max(w.angle, reset.angle);
  w.ratio = std::max(w.ratio, reset.ratio);
  std::cout << "natural-method frames: " << w.frames << ", worst angle error " << w.angle
            << " deg, worst ratio error " << w.ratio << "; open-hand resets " << reset.open_frames
            << " of " << reset.frames << " frames\n";
  EXPECT_GE(w.frames, 30000);
}

TEST(ReferenceMatch, RandomFramesAcrossTheFullRange) {
  Worst w;
  // The shipped (natural) model: at a hand's speed, and frame by frame at random
  // without its smoothing; then curved cubic models in every mode of the mix.
  random_walk_frames(model::default_model(), 20000, 1, w);
  model::ModelSpec unsmoothed = model::default_model();
  unsmoothed.smooth.enabled = false;
  random_frames(unsmoothed, 10000, 11, w);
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
  for (int variant = 0; variant < 3; ++variant) {
    // The shipped (natural) model, the same run as the paper's method, a curved one.
    model::ModelSpec spec =
        variant == 2 ? test_models::curved_model(3, 32, 4) : model::default_model();
    if (variant == 1) spec.method = model::Method::mixed;
    const auto res = model::compile(spec);
    ASSERT_TRUE(res.ok());
    core::Estimator est(res.model);
    reference::Tracker tracker(spec);
    for (const auto& rec : recs)
      for (const auto& trial : rec.trials) {
        est.reset();  // each trial starts from rest, as in glovectl eval
        tracker.reset();
        for (std::size_t i = 0; i < trial.joints.size(); i += 3) {
          const auto s = sim::sensors_from_joints(trial.joints[i]);
          compare(est, tracker, sim::counts_from_sensors(spec.calibration, s), w);
          if (HasFatalFailure()) return;
        }
      }
  }
  std::cout << "recorded frames: " << w.frames << ", worst angle error " << w.angle
            << " deg, worst ratio error " << w.ratio << "\n";
  EXPECT_GE(w.frames, 100000);
}

}  // namespace glovebridge::core
