// On the West/Hogan recordings beside the checkout (../shared/data; CI has
// them): the shipped default model is what `glovectl fit` makes of them, and
// one leave-one-subject-out fold shows the ordering the docs report. The full
// cross-validated table is a docs figure (docs/ACCURACY.md), not a unit test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "glovebridge/evaluation/evaluate.hpp"
#include "glovebridge/fitting/dataset.hpp"
#include "glovebridge/fitting/fit.hpp"
#include "glovebridge/fitting/natural_fit.hpp"
#include "glovebridge/fitting/sensor_recording.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/user_motions.hpp"

namespace glovebridge {
namespace {

const std::string kData = GLOVEBRIDGE_DATA_DIR;

class RealData : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (std::filesystem::is_directory(kData)) {
      trials_ = fitting::load_trials(kData, {});
      fitting::LabelOptions variants;
      variants.source = fitting::LabelSource::variant;
      variant_trials_ = fitting::load_trials(kData, variants);
    }
  }
  void SetUp() override {
    if (trials_.empty()) GTEST_SKIP() << "no recordings at " << kData;
  }
  static inline std::vector<fitting::TrialData> trials_;
  // The same trials labelled MOTION/OBJECT (--label-source variant), as the
  // shipped model is fitted.
  static inline std::vector<fitting::TrialData> variant_trials_;
};

void expect_close(double got, double want, const std::string& what) {
  EXPECT_NEAR(got, want, 1e-9 * std::max(1.0, std::abs(want))) << what;
}

TEST_F(RealData, ShippedDefaultModelIsTheRefit) {
  // The options of firmware/model/default/PROVENANCE.md's command: glovectl
  // fit's defaults (the natural method; K = 32, pooled pairing, eq. 3 as the
  // paper, 100 Hz), one trajectory per object (--label-source variant) and
  // cubics held inside their fitted range (--clamp).
  fitting::FitOptions o;
  o.name = "west-hogan-r2g";
  o.clamp_cubics = true;
  const model::ModelSpec refit = fitting::fit_natural(variant_trials_, {}, {}, o, {});
  const model::ModelSpec& shipped = model::default_model();
  EXPECT_EQ(shipped.name, refit.name);
  EXPECT_NE(shipped.provenance.find("glovectl fit --data ../shared/data/west-hogan-r2g"),
            std::string::npos)
      << shipped.provenance;
  EXPECT_NE(shipped.provenance.find("--label-source variant"), std::string::npos);
  ASSERT_EQ(shipped.motions.size(), 5u);  // five objects of four key motions
  ASSERT_EQ(shipped.motions.size(), refit.motions.size());
  EXPECT_EQ(shipped.method, refit.method);
  EXPECT_EQ(shipped.distance, refit.distance);
  EXPECT_EQ(shipped.clamp_cubics, refit.clamp_cubics);
  for (int f = 0; f < model::kFingers; ++f) {
    const std::string fn = model::kFingerNames[f];
    expect_close(shipped.calibration.gain[f], refit.calibration.gain[f], "gain " + fn);
    expect_close(shipped.calibration.offset[f], refit.calibration.offset[f], "offset " + fn);
    expect_close(shipped.dip.ratio[f], refit.dip.ratio[f], "dip ratio " + fn);
    expect_close(shipped.dip.offset[f], refit.dip.offset[f], "dip offset " + fn);
    expect_close(shipped.baseline.a[f], refit.baseline.a[f], "baseline a " + fn);
    expect_close(shipped.baseline.b[f], refit.baseline.b[f], "baseline b " + fn);
    expect_close(shipped.baseline.c[f], refit.baseline.c[f], "baseline c " + fn);
    expect_close(shipped.baseline.d[f], refit.baseline.d[f], "baseline d " + fn);
  }
  for (int j = 0; j < model::kJoints; ++j) {
    expect_close(shipped.angle_min[j], refit.angle_min[j], "range min");
    expect_close(shipped.angle_max[j], refit.angle_max[j], "range max");
  }
  expect_close(shipped.mix.sigma_deg, refit.mix.sigma_deg, "mix sigma");
  expect_close(shipped.mix.stay, refit.mix.stay, "mix stay");
  expect_close(shipped.mix.reset, refit.mix.reset, "mix reset");
  EXPECT_EQ(shipped.smooth.enabled, refit.smooth.enabled);
  expect_close(shipped.smooth.beta, refit.smooth.beta, "smoothing beta");
  expect_close(shipped.smooth.min_cutoff_hz, refit.smooth.min_cutoff_hz, "smoothing cut-off");
  expect_close(shipped.smooth.rate_hz, refit.smooth.rate_hz, "smoothing rate");
  for (std::size_t p = 0; p < refit.motions.size(); ++p) {
    const auto& a = shipped.motions[p];
    const auto& b = refit.motions[p];
    EXPECT_EQ(a.name, b.name);
    for (int j = 0; j < model::kJoints; ++j) {
      expect_close(a.map.bias[j], b.map.bias[j], b.name + " map bias");
      for (int f = 0; f < model::kFingers; ++f)
        expect_close(a.map.w[j][f], b.map.w[j][f], b.name + " map w");
    }
    ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
    for (std::size_t k = 0; k < a.trajectory.size(); ++k)
      for (int f = 0; f < model::kFingers; ++f)
        expect_close(a.trajectory[k][f], b.trajectory[k][f],
                     b.name + " point " + std::to_string(k));
    for (int f = 0; f < model::kFingers; ++f)
      for (int s = 0; s < model::kCubicSlots; ++s) {
        const std::string what =
            b.name + " cubic " + model::kFingerNames[f] + " " + std::to_string(s);
        for (int c = 0; c < 4; ++c) expect_close(a.cubic[f][s].c[c], b.cubic[f][s].c[c], what);
        expect_close(a.cubic[f][s].s_min, b.cubic[f][s].s_min, what + " s_min");
        expect_close(a.cubic[f][s].s_max, b.cubic[f][s].s_max, what + " s_max");
      }
  }
}

TEST_F(RealData, TheBoardsMotionCalibrationIsWhatGlovectlFitMakesOfTheSameCaptures) {
  // S4's first trial of each object as a glove would have read it (the joints'
  // S through the shipped eq. 4 line backwards, rounded to counts), once as the
  // board's button flow hands it over (model::with_user_motions on the shipped
  // model) and once as `glovectl capture` lines read by `glovectl fit
  // --calibration-capture` from all of the recordings: the same model.
  const model::ModelSpec& shipped = model::default_model();
  const model::Calibration& cal = shipped.calibration;
  std::vector<model::MotionCapture> caps;
  std::vector<fitting::SensorRecording> recordings;
  for (const auto& t : variant_trials_) {
    if (t.subject != "S4" || t.number != 1) continue;
    model::MotionCapture c;
    c.motion = t.motion;
    std::ostringstream jsonl;
    for (std::size_t i = 0; i < t.joints.size(); ++i) {
      const fitting::Sensors s = fitting::sensors_of(t.joints[i]);
      std::array<std::uint16_t, model::kFingers> counts{};
      for (std::size_t f = 0; f < counts.size(); ++f)
        counts[f] = static_cast<std::uint16_t>(
            std::clamp(std::lround((s[f] - cal.offset[f]) / cal.gain[f]), 0L, 4095L));
      const auto t_us = static_cast<std::uint64_t>(std::llround(t.t[i] * 1e6));
      c.t_us.push_back(t_us);
      c.counts.push_back(counts);
      jsonl << "{\"event\":\"frame\",\"t_us\":" << t_us << ",\"counts\":[" << counts[0] << ","
            << counts[1] << "," << counts[2] << "," << counts[3] << "," << counts[4] << "]}\n";
    }
    std::istringstream in(jsonl.str());
    recordings.push_back(fitting::parse_capture(in, t.motion + ".jsonl", t.motion, cal));
    caps.push_back(std::move(c));
  }
  ASSERT_EQ(caps.size(), shipped.motions.size());
  const model::ModelSpec board = model::with_user_motions(shipped, cal, caps);
  fitting::FitOptions o;
  o.name = "west-hogan-r2g";
  o.clamp_cubics = true;
  const model::ModelSpec host = fitting::fit_natural(variant_trials_, {}, recordings, o, {});
  ASSERT_EQ(board.motions.size(), host.motions.size());
  for (std::size_t p = 0; p < host.motions.size(); ++p) {
    const auto& a = board.motions[p];
    const auto& b = host.motions[p];
    ASSERT_EQ(a.name, b.name);
    ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
    for (std::size_t k = 0; k < b.trajectory.size(); ++k)
      for (int f = 0; f < model::kFingers; ++f)
        expect_close(a.trajectory[k][static_cast<std::size_t>(f)],
                     b.trajectory[k][static_cast<std::size_t>(f)], b.name + " point");
    for (int j = 0; j < model::kJoints; ++j) expect_close(a.map.bias[j], b.map.bias[j], "bias");
    // And the user's trajectory is not the population's.
    EXPECT_GT(std::abs(a.trajectory[16][1] - shipped.motions[p].trajectory[16][1]), 0.5) << b.name;
  }
}

TEST_F(RealData, OneSubjectHeldOut) {
  // Fold S7 of leave-one-subject-out. The paper's method loses to the linear
  // map on this glove (docs/ACCURACY.md explains why); the core and the double
  // reference agree on the very same frames, angles and motion mix alike.
  std::vector<fitting::TrialData> train, test;
  for (const auto& t : trials_) (t.subject == "S7" ? test : train).push_back(t);
  ASSERT_FALSE(test.empty());
  evaluation::RunOptions o;
  o.method = evaluation::EvalMethod::linear;
  const auto linear = evaluation::run_method(train, test, nullptr, o);
  o.method = evaluation::EvalMethod::paper;
  const auto paper = evaluation::run_method(train, test, nullptr, o);
  o.reference = true;
  const auto reference = evaluation::run_method(train, test, nullptr, o);
  EXPECT_EQ(linear.frames, paper.frames);
  EXPECT_LT(linear.overall.rms(), paper.overall.rms());
  // The paper's loss is mostly eq. 3 on DIP (this glove's DIP readings are small).
  EXPECT_GT(paper.group[2].rms(), 2 * linear.group[2].rms());
  EXPECT_NEAR(reference.overall.rms(), paper.overall.rms(), 0.05);
  ASSERT_GT(paper.dominant.frames, 0);
  EXPECT_NEAR(reference.dominant.share(), paper.dominant.share(), 0.01);
}

TEST_F(RealData, NaturalMethodBeatsLinearForANewUserWithACalibration) {
  // Fold S7 with the user calibration of issue 8: S7's trial 1 lends its
  // sensor readings to the trajectories, trials 2-4 are scored for both.
  evaluation::Training train;
  std::vector<fitting::TrialData> test;
  for (const auto& t : trials_) {
    if (t.subject != "S7")
      train.population.push_back(t);
    else
      (t.number == 1 ? train.calibration : test).push_back(t);
  }
  ASSERT_FALSE(test.empty());
  evaluation::RunOptions o;
  o.method = evaluation::EvalMethod::linear;
  const auto linear = evaluation::run_method(train, test, nullptr, o);
  o.method = evaluation::EvalMethod::default_model;
  const auto natural = evaluation::run_method(train, test, nullptr, o);
  o.reference = true;
  const auto reference = evaluation::run_method(train, test, nullptr, o);
  EXPECT_EQ(linear.frames, natural.frames);
  EXPECT_NEAR(reference.overall.rms(), natural.overall.rms(), 0.01);
  // Below linear as the issues score it: the mean over the 7 held-out subjects
  // (since issue 15's prior blend the default loses the S1 and S7 folds alone:
  // 14.55 against 14.04 on S7, 14.83 against 15.08 over the folds).
  evaluation::RunOptions cv;
  cv.calibration_trial = 1;
  auto fold_mean = [&](evaluation::EvalMethod m) {
    cv.method = m;
    double sum = 0;
    const auto folds = evaluation::cross_validate_subjects(trials_, cv);
    for (const auto& f : folds) sum += f.metrics.overall.rms();
    return sum / static_cast<double>(folds.size());
  };
  EXPECT_LT(fold_mean(evaluation::EvalMethod::default_model),
            fold_mean(evaluation::EvalMethod::linear));
  // No joint leaves the anatomical limits.
  model::ModelSpec spec =
      fitting::fit_natural(train.population, {}, fitting::sensor_recordings(train.calibration),
                           fitting::FitOptions{}, {});
  for (int j = 0; j < model::kJoints; ++j) {
    EXPECT_GE(spec.angle_min[j], fitting::kAnatomicalMin[j]);
    EXPECT_LE(spec.angle_max[j], fitting::kAnatomicalMax[j]);
  }
}

}  // namespace
}  // namespace glovebridge
