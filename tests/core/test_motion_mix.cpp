#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/core/motion_mix.hpp"
#include "glovebridge/model/compile.hpp"
#include "glovebridge/reference/reference_estimator.hpp"
#include "test_models.hpp"

namespace glovebridge::core {

namespace {

model::ModelSpec two_lines() {
  model::ModelSpec spec;
  spec.name = "two";
  spec.calibration = test_models::exact_calibration();
  model::Motion a, b;
  a.name = "a";
  b.name = "b";
  a.trajectory = {{0, 0, 0, 0, 0}, {100, 100, 100, 100, 100}};
  b.trajectory = {{0, 0, 0, 0, 0}, {100, 0, 0, 0, 0}, {100, 100, 0, 0, 0}};
  spec.motions = {a, b};
  return spec;
}

core::Model compiled(const model::ModelSpec& spec) {
  auto res = model::compile(spec);
  EXPECT_TRUE(res.ok()) << (res.errors.empty() ? "" : res.errors[0]);
  return res.model;
}

}  // namespace

TEST(MotionMix, TwoMotionsFollowEquation5Exactly) {
  const auto spec = two_lines();
  const core::Model m = compiled(spec);
  core::Estimator est(m);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> c(0, 2000);
  for (int i = 0; i < 2000; ++i) {
    core::Counts counts{};
    for (auto& v : counts) v = static_cast<std::uint16_t>(c(rng));
    const auto ref = reference::estimate(spec, counts);
    const auto l = reference::motion_distances(spec, ref.s);
    if (l[0] == 0 || l[1] == 0) continue;
    // eq. 5: r_a = l_b / (l_a + l_b), r_b = l_a / (l_a + l_b)
    ASSERT_NEAR(ref.ratio[0], l[1] / (l[0] + l[1]), 1e-12);
    ASSERT_NEAR(ref.ratio[1], l[0] / (l[0] + l[1]), 1e-12);
    core::Output out;
    est.step(counts, out);
    ASSERT_NEAR(core::to_double(out.ratio[0]), l[1] / (l[0] + l[1]), 0.002);
    ASSERT_EQ(out.ratio[0].raw + out.ratio[1].raw, 65536);
  }
}

TEST(MotionMix, ExactHitOnAPointGivesRatioOne) {
  const auto spec = two_lines();
  const core::Model m = compiled(spec);
  core::Estimator est(m);
  // S = counts / 16: (100, 100, 0, 0, 0) is motion b's last point.
  const core::Counts counts{1600, 1600, 0, 0, 0};
  core::Output out;
  est.step(counts, out);
  EXPECT_EQ(out.distance[1], 0u);
  EXPECT_EQ(out.ratio[1].raw, 65536);
  EXPECT_EQ(out.ratio[0].raw, 0);
  const auto ref = reference::estimate(spec, counts);
  EXPECT_EQ(ref.ratio[1], 1.0);
  EXPECT_EQ(ref.ratio[0], 0.0);
}

TEST(MotionMix, PolylineSeesTheSegmentBetweenPoints) {
  auto spec = two_lines();
  // (50, 50, 50, 50, 50) lies halfway along motion a's only segment.
  const core::Counts counts{800, 800, 800, 800, 800};
  {
    core::Model m = compiled(spec);
    core::Output out;
    core::Estimator(m).step(counts, out);
    EXPECT_EQ(out.distance[0], 0u);
    EXPECT_EQ(out.ratio[0].raw, 65536);
  }
  spec.distance = model::MixDistance::points;
  {
    core::Model m = compiled(spec);
    core::Output out;
    core::Estimator(m).step(counts, out);
    // Nearest sample point is an end: sqrt(5) * 50 degrees away.
    EXPECT_NEAR(out.distance[0] / 65536.0, std::sqrt(5.0) * 50, 1e-3);
    const auto ref = reference::estimate(spec, counts);
    EXPECT_NEAR(reference::motion_distances(spec, ref.s)[0], std::sqrt(5.0) * 50, 1e-9);
  }
}

TEST(MotionMix, TwoExactHitsShareTheMix) {
  core::Distances l{};
  l[0] = 0;
  l[1] = 5 << 16;
  l[2] = 0;
  core::Ratios r;
  core::mix_ratios(l, 3, r);
  EXPECT_EQ(r[0].raw + r[2].raw, 65536);
  EXPECT_EQ(r[0].raw, 32768);
  EXPECT_EQ(r[1].raw, 0);
}

TEST(MotionMix, RatiosSumToOneForEveryInput) {
  const auto spec = test_models::curved_model(8, 64, 5);
  const core::Model m = compiled(spec);
  core::Estimator est(m);
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> c(0, 4095);
  for (int i = 0; i < 5000; ++i) {
    core::Counts counts{};
    for (auto& v : counts) v = static_cast<std::uint16_t>(c(rng));
    core::Output out;
    est.step(counts, out);
    int sum = 0;
    for (int p = 0; p < out.motion_count; ++p) {
      ASSERT_GE(out.ratio[p].raw, 0);
      sum += out.ratio[p].raw;
    }
    ASSERT_EQ(sum, 65536);
    const auto ref = reference::estimate(spec, counts);
    ASSERT_NEAR(std::accumulate(ref.ratio.begin(), ref.ratio.end(), 0.0), 1.0, 1e-12);
  }
}

// The chunked search skips parts of a trajectory; it must still find the true
// shortest distance, for inputs near the trajectories (where the skipping is
// most aggressive) and far from them.
TEST(MotionMix, ChunkedSearchFindsTheTrueShortestDistance) {
  for (auto how : {model::MixDistance::polyline, model::MixDistance::points}) {
    auto spec = test_models::curved_model(4, 64, 13);
    spec.distance = how;
    const auto m = compiled(spec);
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-40, 300);
    std::normal_distribution<double> near(0, 2);
    for (int i = 0; i < 6000; ++i) {
      reference::Sensors s{};
      const auto& tr = spec.motions[i % 4].trajectory;
      for (int f = 0; f < 5; ++f) s[f] = i % 2 ? u(rng) : tr[(i / 2) % tr.size()][f] + near(rng);
      core::Sensors cs{};
      for (int f = 0; f < 5; ++f) cs[f] = core::Q16::from_raw(int(std::lround(s[f] * 65536)));
      reference::Sensors back{};
      for (int f = 0; f < 5; ++f) back[f] = core::to_double(cs[f]);
      const auto want = reference::motion_distances(spec, back);
      for (int p = 0; p < 4; ++p)
        ASSERT_NEAR(core::distance_to_motion(m.motion[p], cs, m.distance) / 65536.0, want[p], 2e-4)
            << "motion " << p << " input " << i;
    }
  }
}

// The ratios as eq. 5's integers with the compiler's 64-bit divisions: what
// mix_ratios must give on every target, also where it divides by
// multiplications (armhf: GLOVEBRIDGE_NO_DIVIDER), from near hits to far
// distances and with every motion count.
TEST(MotionMix, RatiosAreTheExactQuotientsOnEveryTarget) {
  std::mt19937_64 rng(20261224);
  for (int trial = 0; trial < 200000; ++trial) {
    const int count = 1 + static_cast<int>(rng() % core::kMaxMotions);
    core::Distances l{};
    for (int p = 0; p < count; ++p)
      l[p] = static_cast<std::uint32_t>((rng() >> (32 + rng() % 32)) | 1u);
    std::array<std::uint64_t, core::kMaxMotions> inv{};
    std::uint64_t sum = 0;
    for (int p = 0; p < count; ++p) sum += inv[p] = (std::uint64_t{1} << 46) / l[p];
    std::array<std::int32_t, core::kMaxMotions> want{};
    std::int32_t total = 0;
    int largest = 0;
    for (int p = 0; p < count; ++p) {
      want[p] = static_cast<std::int32_t>(((inv[p] << 16) + sum / 2) / sum);
      total += want[p];
      if (want[p] > want[largest]) largest = p;
    }
    want[largest] += 65536 - total;
    core::Ratios r;
    core::mix_ratios(l, count, r);
    for (int p = 0; p < count; ++p) ASSERT_EQ(r[p].raw, want[p]) << "trial " << trial << " p " << p;
  }
}

}  // namespace glovebridge::core
