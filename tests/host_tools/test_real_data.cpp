// On the West/Hogan recordings beside the checkout (../shared/data; CI has
// them): the shipped default model is what `glovectl fit` makes of them, and
// one leave-one-subject-out fold shows the ordering the docs report. The full
// cross-validated table is a docs figure (docs/ACCURACY.md), not a unit test.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "glovebridge/evaluation/evaluate.hpp"
#include "glovebridge/fitting/dataset.hpp"
#include "glovebridge/fitting/fit.hpp"

namespace glovebridge {
namespace {

const std::string kData = GLOVEBRIDGE_DATA_DIR;

class RealData : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (std::filesystem::is_directory(kData)) trials_ = fitting::load_trials(kData, {});
  }
  void SetUp() override {
    if (trials_.empty()) GTEST_SKIP() << "no recordings at " << kData;
  }
  static inline std::vector<fitting::TrialData> trials_;
};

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

}  // namespace
}  // namespace glovebridge
