#include <gtest/gtest.h>

#include "glovebridge/evaluation/evaluate.hpp"
#include "glovebridge/evaluation/report.hpp"
#include "glovebridge/fitting/dataset.hpp"
#include "synthetic.hpp"

namespace glovebridge::evaluation {
namespace {

using testing::SynthMotion;
using testing::TempDir;

// Equal split holds exactly on the fingers when MCP = PIP and DIP = 2/3 PIP.
SynthMotion equal_split_motion() {
  SynthMotion m{"even", {0, 0, 0, 0, 0}, {80, 160, 170, 150, 140}, {}, 2.0 / 3.0, 0.0, 1.0};
  for (auto& c : m.cubic) c = {0, 0.5, 0, 0};
  return m;
}

std::vector<fitting::TrialData> load(const TempDir& dir) {
  return fitting::load_trials(dir.str(), {});
}

TEST(Evaluate, EqualSplitIsExactOnEvenFingers) {
  TempDir dir("even");
  testing::write_recording(dir.file("S1_even.csv"), {equal_split_motion()}, 2, 200, 1.0);
  const auto trials = load(dir);
  RunOptions o;
  o.method = EvalMethod::equal_split;
  const Metrics m = run_method(Training{}, trials, nullptr, o);
  EXPECT_GT(m.frames, 150);
  // Only the 12-bit quantisation (0.1 degree per count) is left on the fingers.
  for (int g : {0, 1, 2}) EXPECT_LT(m.group[g].rms(), 0.1) << kGroupNames[g];
  // The thumb: slot-literal split (CMC = S/2, MCP = S/2, IP = S/3) against the
  // synthetic thumb (CMC = 0.2 S + 5, MCP = IP = S/2): far from exact.
  EXPECT_GT(m.group[3].rms(), 5.0);
  EXPECT_FALSE(m.has_ratios);
  EXPECT_TRUE(metrics_json(m)["dominant_motion_accuracy"].is_null());
}

TEST(Evaluate, MetricsAgreeWithADirectComputation) {
  TempDir dir("direct");
  testing::write_recording(dir.file("S1_two.csv"), testing::two_motions(), 1, 50, 0.5);
  auto trials = load(dir);
  RunOptions o;
  o.method = EvalMethod::equal_split;
  o.eval.rate_hz = 0;  // frames = rows, so the direct computation below sees the same frames
  const Metrics m = run_method(Training{}, trials, nullptr, o);
  double sq = 0, ab = 0;
  long long n = 0;
  for (const auto& t : trials)
    for (const auto& row : t.joints) {
      const auto s = fitting::sensors_of(row);
      for (int f = 0; f < model::kFingers; ++f) {
        const double q = std::round((s[f] + 100) / 0.1) * 0.1 - 100;  // the 12-bit reading
        const double est[3] = {q / 2, q / 2, q / 3};
        for (int k = 0; k < 3; ++k) {
          const double e = est[k] - row[f * 3 + k];
          sq += e * e;
          ab += std::abs(e);
          ++n;
        }
      }
    }
  EXPECT_EQ(m.overall.n, n);
  EXPECT_NEAR(m.overall.rms(), std::sqrt(sq / n), 2e-3);  // Q16.16 output rounding
  EXPECT_NEAR(m.overall.mae(), ab / n, 2e-3);
}

TEST(Evaluate, PaperMethodNamesTheRightMotionAndMatchesTheReference) {
  TempDir dir("paper");
  const auto motions = testing::two_motions();
  testing::write_recording(dir.file("S1_a.csv"), motions, 3, 300, 1.0, 1);
  const auto trials = load(dir);
  RunOptions o;
  o.method = EvalMethod::paper;
  const Metrics core = run_method(trials, trials, nullptr, o);
  ASSERT_TRUE(core.has_ratios);
  // The two trajectories are far apart late in the trial: every late frame is
  // nearest its own motion.
  EXPECT_GT(core.dominant.frames, 0);
  EXPECT_DOUBLE_EQ(core.dominant.share(), 1.0);
  EXPECT_EQ(core.dominant_by_motion.size(), 2u);
  o.reference = true;
  const Metrics ref = run_method(trials, trials, nullptr, o);
  EXPECT_EQ(ref.frames, core.frames);
  EXPECT_NEAR(ref.overall.rms(), core.overall.rms(), 0.05);
  EXPECT_DOUBLE_EQ(ref.dominant.share(), 1.0);
  // The finger MCPs follow the generating cubics; what is left is blending
  // with the other motion where the trajectories are close (the open hand).
  EXPECT_LT(core.group[0].rms(), 5.0);
}

TEST(Evaluate, LinearIsExactOnAffineDataAndNoiseCosts) {
  TempDir dir("lin");
  auto m1 = equal_split_motion();
  auto m2 = m1;
  m2.name = "other";
  m2.span = {30, 100, 20, 160, 60};
  testing::write_recording(dir.file("S1_l.csv"), {m1, m2}, 2, 200, 1.0);
  const auto trials = load(dir);
  RunOptions o;
  o.method = EvalMethod::linear;
  const Metrics clean = run_method(trials, trials, nullptr, o);
  EXPECT_LT(clean.overall.rms(), 0.1);
  o.eval.noise_deg = 2.0;
  const Metrics noisy = run_method(trials, trials, nullptr, o);
  const Metrics again = run_method(trials, trials, nullptr, o);
  EXPECT_GT(noisy.overall.rms(), 0.5);
  EXPECT_DOUBLE_EQ(noisy.overall.rms(), again.overall.rms());  // the seed fixes the noise
  o.eval.seed = 2;
  EXPECT_NE(run_method(trials, trials, nullptr, o).overall.rms(), noisy.overall.rms());
}

TEST(CrossValidate, OneFoldPerSubjectAndEveryFrameOnce) {
  TempDir dir("cv");
  for (int s = 1; s <= 3; ++s)
    testing::write_recording(dir.file("S" + std::to_string(s) + "_a.csv"), testing::two_motions(),
                             2, 60, 1.0, static_cast<unsigned>(s));
  const auto trials = load(dir);
  RunOptions o;
  o.method = EvalMethod::paper;
  const auto folds = cross_validate_subjects(trials, o);
  ASSERT_EQ(folds.size(), 3u);
  EXPECT_EQ(folds[0].name, "S1");
  EXPECT_EQ(folds[2].name, "S3");
  long long frames = 0;
  for (const auto& f : folds) frames += f.metrics.frames;
  o.eval = {};
  EXPECT_EQ(frames, run_method(trials, trials, nullptr, o).frames);

  const auto j = folds_json(folds);
  ASSERT_EQ(j["folds"].size(), 3u);
  double mean = 0;
  for (const auto& f : j["folds"]) mean += f["overall_rms_deg"].get<double>() / 3;
  EXPECT_NEAR(j["overall_rms_deg"].get<double>(), mean, 1e-12);
  for (const char* key : {"overall_rms_deg", "joint_rms_deg", "group_rms_deg", "motion_rms_deg",
                          "dominant_motion_accuracy", "frames", "folds", "pooled"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["joint_rms_deg"].size(), 15u);
  EXPECT_TRUE(j["joint_rms_deg"].contains("little_dip"));

  auto one = trials;
  for (auto& t : one) t.subject = "S1";
  EXPECT_THROW(cross_validate_subjects(one, o), std::invalid_argument);
  one[0].subject.clear();
  EXPECT_THROW(cross_validate_subjects(one, o), std::invalid_argument);
}

// Says the same mix on every frame and counts the resets.
class FixedMix : public FrameEstimator {
 public:
  explicit FixedMix(std::vector<double> ratio) : ratio_(std::move(ratio)) {}
  void reset() override { ++resets; }
  void step(const sim::CountVector& c, Prediction& out) override {
    if (poses.empty() || poses.back() != c[1]) poses.push_back(c[1]);
    out = {};
    out.motion_count = static_cast<int>(ratio_.size());
    for (std::size_t i = 0; i < ratio_.size(); ++i) out.ratio[i] = ratio_[i];
  }
  int resets = 0;
  std::vector<int> poses;  // the index finger's counts, each time they change

 private:
  std::vector<double> ratio_;
};

// A still hand held for 20 frames, every joint at `pose` degrees.
fitting::TrialData still_trial(const std::string& subject, const std::string& motion, int number,
                               double pose = 0, const std::string& file = "") {
  fitting::TrialData t;
  t.subject = subject;
  t.motion = motion;
  t.number = number;
  t.origin = subject + "_" + (file.empty() ? motion : file) + ":" + std::to_string(number);
  for (int k = 0; k < 20; ++k) {
    t.t.push_back(0.01 * k);
    fitting::Joints j;
    j.fill(pose);
    t.joints.push_back(j);
  }
  return t;
}

TEST(Evaluate, VariantsScoreAsTheirKeyMotion) {
  // pinch has the largest single ratio, but grip's two variants together have
  // more: the dominant motion is grip, and the scores are by key motion.
  FixedMix est({0.3, 0.3, 0.4});
  const std::vector<std::string> names = {"grip/box", "grip/can", "pinch"};
  const std::vector<fitting::TrialData> trials = {still_trial("S1", "grip/can", 1),
                                                  still_trial("S1", "pinch/pen", 2)};
  const Metrics m = evaluate(trials, est, fitting::FitOptions::default_calibration(), names, {});
  ASSERT_EQ(m.dominant_by_motion.size(), 2u);
  EXPECT_DOUBLE_EQ(m.dominant_by_motion.at("grip").share(), 1.0);
  EXPECT_DOUBLE_EQ(m.dominant_by_motion.at("pinch").share(), 0.0);
  EXPECT_EQ(m.motion.count("grip/can"), 0u);
  EXPECT_EQ(m.motion.count("grip"), 1u);
}

TEST(Evaluate, ContinuousPlaybackResetsOnlyBetweenSubjects) {
  const std::vector<fitting::TrialData> trials = {
      still_trial("S1", "a", 2), still_trial("S2", "a", 1), still_trial("S1", "b", 1)};
  const auto cal = fitting::FitOptions::default_calibration();
  FixedMix apart({1.0});
  evaluate(trials, apart, cal, {"a"}, {});
  EXPECT_EQ(apart.resets, 3);  // every trial afresh
  EvalOptions session;
  session.continuous = true;
  FixedMix together({1.0});
  const Metrics m = evaluate(trials, together, cal, {"a"}, session);
  EXPECT_EQ(together.resets, 2);  // S1's two trials back to back, then S2
  EXPECT_EQ(m.frames, 60);        // every frame still scored once
}

TEST(Evaluate, ASessionAlternatesMotionsWherePossible) {
  // By file the two harness objects come first; the session puts the grip
  // between them, so no two consecutive grasps are the same motion.
  const std::vector<fitting::TrialData> trials = {
      still_trial("S1", "harness/untied", 1, 20, "b_untied"),
      still_trial("S1", "grip/box", 1, 30, "c_box"),
      still_trial("S1", "harness/tied", 1, 10, "a_tied")};
  const auto cal = fitting::FitOptions::default_calibration();
  EvalOptions session;
  session.continuous = true;
  FixedMix est({1.0});
  evaluate(trials, est, cal, {"grip/box"}, session);
  FixedMix apart({1.0});
  evaluate({trials[2], trials[1], trials[0]}, apart, cal, {"grip/box"}, {});
  ASSERT_EQ(apart.poses.size(), 3u);
  // The order played: tied (10 deg), box (30), untied (20).
  EXPECT_EQ(est.poses, apart.poses);
}

TEST(Methods, NamesRoundTripAndSpecsFollowThePaper) {
  for (const auto& name : method_names()) {
    const auto m = parse_method(name);
    ASSERT_TRUE(m.has_value()) << name;
    EXPECT_EQ(method_name(*m), name);
  }
  EXPECT_FALSE(parse_method("cubic").has_value());
  model::ModelSpec fitted;
  fitted.distance = model::MixDistance::points;
  fitted.clamp_cubics = true;
  fitted.dip.ratio.fill(0.3);
  const auto paper = spec_for(EvalMethod::paper, fitted);
  EXPECT_EQ(paper.distance, model::MixDistance::polyline);
  EXPECT_FALSE(paper.clamp_cubics);
  EXPECT_DOUBLE_EQ(paper.dip.ratio[1], 2.0 / 3.0);
  EXPECT_EQ(spec_for(EvalMethod::paper_points, fitted).distance, model::MixDistance::points);
  EXPECT_EQ(spec_for(EvalMethod::baseline, fitted).method, model::Method::baseline);
  EXPECT_TRUE(spec_for(EvalMethod::default_model, fitted).clamp_cubics);  // kept as fitted
}

TEST(CrossValidate, CalibrationTrialIsNeverScored) {
  // Trials numbered 1..4 per subject (the synthetic files number repetitions
  // through the file): with --calibration-trial 1, trial 1 is never scored,
  // for every method alike.
  TempDir dir("cal");
  for (int s = 1; s <= 3; ++s)
    testing::write_recording(dir.file("S" + std::to_string(s) + "_a.csv"), testing::two_motions(),
                             2, 60, 1.0, static_cast<unsigned>(s));
  const auto trials = load(dir);
  std::vector<fitting::TrialData> second;
  for (const auto& t : trials)
    if (t.number != 1) second.push_back(t);
  ASSERT_FALSE(second.empty());
  ASSERT_LT(second.size(), trials.size());
  RunOptions o;
  o.calibration_trial = 1;
  for (EvalMethod m : {EvalMethod::linear, EvalMethod::default_model}) {
    o.method = m;
    long long frames = 0;
    for (const auto& f : cross_validate_subjects(trials, o)) frames += f.metrics.frames;
    RunOptions plain;
    plain.method = EvalMethod::linear;
    EXPECT_EQ(frames, run_method(trials, second, nullptr, plain).frames) << method_name(m);
  }
  o.calibration_trial = 7;  // no such trial: refused, not silently ignored
  EXPECT_THROW(cross_validate_subjects(trials, o), std::invalid_argument);
}

TEST(CrossValidate, TrialFoldsHoldOutEachTrialNumberOfEachSubject) {
  TempDir dir("trial");
  for (int s = 1; s <= 2; ++s)
    testing::write_recording(dir.file("S" + std::to_string(s) + "_a.csv"), testing::two_motions(),
                             3, 60, 1.0, static_cast<unsigned>(s));
  const auto trials = load(dir);
  RunOptions o;
  o.method = EvalMethod::default_model;
  const auto folds = cross_validate_trials(trials, o);
  ASSERT_EQ(folds.size(), 12u);  // 2 subjects x 6 trial numbers (2 motions x 3)
  EXPECT_EQ(folds[0].name, "S1/1");
  EXPECT_EQ(folds[11].name, "S2/6");
  long long frames = 0;
  for (const auto& f : folds) frames += f.metrics.frames;
  RunOptions plain;
  plain.method = EvalMethod::linear;
  EXPECT_EQ(frames, run_method(trials, trials, nullptr, plain).frames);
  // Nested tuning runs inside each fold and says what it chose.
  o.tune = true;
  o.tune_grid = default_tune_grid(o.natural_options);
  o.tune_grid.resize(2);
  const auto tuned = cross_validate_trials(trials, o);
  ASSERT_EQ(tuned.size(), 12u);
  EXPECT_NE(tuned[0].metrics.tuned.find("mix-sigma"), std::string::npos);
}

}  // namespace
}  // namespace glovebridge::evaluation
