#include <gtest/gtest.h>

#include <set>

#include "glovebridge/fitting/dataset.hpp"
#include "glovebridge/fitting/fit.hpp"
#include "glovebridge/model/model_file.hpp"
#include "synthetic.hpp"

namespace glovebridge::fitting {
namespace {

using testing::SynthMotion;
using testing::TempDir;

const model::Motion& motion(const model::ModelSpec& spec, const std::string& name) {
  for (const auto& m : spec.motions)
    if (m.name == name) return m;
  throw std::runtime_error("no motion " + name);
}

TEST(MotionMap, ParsesAndRejects) {
  const auto m = parse_motion_map("screwdriver=grip, ziptie = pinch,scissors");
  EXPECT_EQ(m.size(), 3u);
  EXPECT_EQ(m.at("screwdriver"), "grip");
  EXPECT_EQ(m.at("ziptie"), "pinch");
  EXPECT_EQ(m.at("scissors"), "scissors");
  EXPECT_THROW(parse_motion_map("a=b,,c"), std::invalid_argument);
  EXPECT_THROW(parse_motion_map("a=b,a=c"), std::invalid_argument);
  EXPECT_THROW(parse_motion_map("=b"), std::invalid_argument);
}

TEST(LoadTrials, LabelsChosenMappedAndFromFileNames) {
  TempDir dir("load");
  testing::write_recording(dir.file("S1_box.csv"), testing::two_motions(), 2, 40, 1.0);
  testing::write_recording(dir.file("S2_box.csv"), testing::two_motions(), 2, 40, 1.0);
  const auto all = load_trials(dir.str(), {});
  ASSERT_EQ(all.size(), 8u);
  EXPECT_EQ(subjects_of(all), (std::vector<std::string>{"S1", "S2"}));
  EXPECT_EQ(motions_of(all), (std::vector<std::string>{"grip", "point"}));
  EXPECT_NE(all[0].origin.find("S1_box.csv:2"), std::string::npos) << all[0].origin;

  LabelOptions chosen;
  chosen.map = parse_motion_map("grip=power");
  const auto some = load_trials(dir.str(), chosen);
  ASSERT_EQ(some.size(), 4u);
  for (const auto& t : some) EXPECT_EQ(t.motion, "power");

  LabelOptions by_file;
  by_file.source = LabelSource::file;
  const auto files = load_trials(dir.str(), by_file);
  for (const auto& t : files) EXPECT_EQ(t.motion, "box");

  // Variants: the column's motion (after the map), the file's object after '/'.
  LabelOptions variants;
  variants.source = LabelSource::variant;
  variants.map = parse_motion_map("grip=power,point");
  const auto v = load_trials(dir.str(), variants);
  ASSERT_EQ(v.size(), 8u);
  std::set<std::string> names;
  for (const auto& t : v) names.insert(t.motion);
  EXPECT_EQ(names, (std::set<std::string>{"power/box", "point/box"}));
  EXPECT_EQ(model::key_motion("power/box"), "power");
  EXPECT_EQ(model::key_motion("power"), "power");
}

TEST(Fit, AverageTrajectoryIgnoresTrialDuration) {
  // Trials of different durations and sampling follow the same path in
  // normalised time; their average is that path.
  TempDir dir("avg");
  const auto motions = testing::two_motions();
  testing::write_recording(dir.file("S1_a.csv"), {motions[0]}, 3, 300, 2.0);
  const auto trials = load_trials(dir.str(), {});
  std::vector<const TrialData*> p;
  for (const auto& t : trials) p.push_back(&t);
  const auto mean = average_trajectory(p, 9);
  ASSERT_EQ(mean.size(), 9u);
  for (int k = 0; k < 9; ++k) {
    const auto want = motions[0].joints_at(k / 8.0);
    for (int j = 0; j < model::kJoints; ++j) EXPECT_NEAR(mean[k][j], want[j], 0.2) << k << "," << j;
  }
}

class FitSynthetic : public ::testing::TestWithParam<Pairing> {};

TEST_P(FitSynthetic, RecoversTheGeneratingCubicsAndTrajectory) {
  TempDir dir("fit");
  const auto motions = testing::two_motions();
  testing::write_recording(dir.file("S1_x.csv"), motions, 3, 400, 1.5);
  const auto trials = load_trials(dir.str(), {});
  FitOptions o;
  o.points = 16;
  o.pairing = GetParam();
  const model::ModelSpec spec = fit_model(trials, o);
  EXPECT_EQ(model::validate(spec), "");
  ASSERT_EQ(spec.motions.size(), 2u);
  for (const SynthMotion& sm : motions) {
    const model::Motion& m = motion(spec, sm.name);
    ASSERT_EQ(m.trajectory.size(), 16u);
    for (int f = 0; f < model::kFingers; ++f) {
      EXPECT_NEAR(m.trajectory.front()[f], sm.s0[f], 0.5);
      EXPECT_NEAR(m.trajectory.back()[f], sm.s0[f] + sm.span[f], 0.5);
      // Slot 0 of the fingers and slot 1 of the thumb are the generating cubic;
      // check it where it was fitted, by value (coefficients trade off). The
      // tolerance covers linear interpolation between rows on a curve.
      const int slot = f == 0 ? 1 : 0;
      const model::Cubic& c = m.cubic[f][slot];
      EXPECT_NEAR(c.s_min, sm.s0[f], 1.0);
      EXPECT_NEAR(c.s_max, sm.s0[f] + sm.span[f], 1.0);
      for (double s = c.s_min; s <= c.s_max; s += 10) {
        const double got = c.c[0] + s * (c.c[1] + s * (c.c[2] + s * c.c[3]));
        EXPECT_NEAR(got, SynthMotion::eval(sm.cubic[f], s), 0.01) << sm.name << " finger " << f;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Pairings, FitSynthetic, ::testing::Values(Pairing::pooled, Pairing::time));

TEST(Fit, BaselineAndFittedDipCoupling) {
  // Joint 3 = 0.4 S + 2 (a linear "cubic"), dip = 0.5 pip + 3: eqs. 1-2 and the
  // fitted eq. 3 must find exactly these lines.
  SynthMotion m{"m", {0, 0, 0, 0, 0}, {100, 120, 130, 140, 150}, {}, 0.5, 3.0, 1.0};
  for (auto& c : m.cubic) c = {2, 0.4, 0, 0};
  TempDir dir("base");
  testing::write_recording(dir.file("S1_m.csv"), {m}, 2, 100, 1.0);
  FitOptions o;
  o.dip = DipFit::fitted;
  const auto spec = fit_model(load_trials(dir.str(), {}), o);
  for (int f = 1; f < model::kFingers; ++f) {
    EXPECT_NEAR(spec.baseline.a[f], 0.4, 1e-9);
    EXPECT_NEAR(spec.baseline.b[f], 2, 1e-7);
    // dip = 0.5 (S - j3) + 3 = 0.5 (0.6 S - 2) + 3 and S = (j3 - 2) / 0.4:
    // dip = 0.75 j3 + 0.5, exactly linear in j3.
    EXPECT_NEAR(spec.baseline.c[f], 0.75, 1e-9);
    EXPECT_NEAR(spec.baseline.d[f], 0.5, 1e-7);
    EXPECT_NEAR(spec.dip.ratio[f], 0.5, 1e-9);
    EXPECT_NEAR(spec.dip.offset[f], 3, 1e-7);
  }
  o.dip = DipFit::paper;
  const auto paper = fit_model(load_trials(dir.str(), {}), o);
  EXPECT_DOUBLE_EQ(paper.dip.ratio[2], 2.0 / 3.0);
}

TEST(Fit, RefusesUnusableInput) {
  TempDir dir("refuse");
  std::vector<SynthMotion> nine;
  for (int i = 0; i < 9; ++i) {
    auto m = testing::two_motions()[0];
    m.name = "m" + std::to_string(i);
    nine.push_back(m);
  }
  testing::write_recording(dir.file("S1_many.csv"), nine, 1, 20, 1.0);
  const auto trials = load_trials(dir.str(), {});
  EXPECT_THROW(fit_model(trials, {}), std::invalid_argument);  // > 8 motions
  FitOptions o;
  o.points = 65;
  EXPECT_THROW(fit_model({trials[0]}, o), std::invalid_argument);
  auto unlabelled = trials;
  for (auto& t : unlabelled) t.motion.clear();
  EXPECT_THROW(fit_model(unlabelled, {}), std::invalid_argument);
}

TEST(Fit, LinearMapIsExactOnAffineData) {
  // Joints that are affine in S (a linear cubic and S - it) are reproduced exactly.
  SynthMotion m{"m", {1, 2, 3, 4, 5}, {80, 120, 100, 140, 90}, {}, 2.0 / 3.0, 1.0, 1.0};
  for (int f = 0; f < model::kFingers; ++f) m.cubic[f] = {1.0 + f, 0.3 + 0.05 * f, 0, 0};
  SynthMotion m2 = m;
  m2.name = "m2";
  m2.span = {40, 150, 20, 60, 130};  // another direction, so the five S are not collinear
  TempDir dir("linear");
  testing::write_recording(dir.file("S1_m.csv"), {m, m2}, 2, 100, 1.0);
  const auto trials = load_trials(dir.str(), {});
  const LinearMap map = fit_linear(trials, 100);
  for (const auto& t : trials)
    for (const auto& row : t.joints) {
      const auto est = map.apply(sensors_of(row));
      for (int j = 0; j < model::kJoints; ++j) ASSERT_NEAR(est[j], row[j], 1e-6);
    }
}

}  // namespace
}  // namespace glovebridge::fitting
