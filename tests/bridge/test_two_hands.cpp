// Two gloves, one bridge: where each hand's model comes from, and that each
// hand runs its own model (a calibration in one hand's file moves that hand's
// angles only, and a reload of it too). The end-to-end unplug test is
// two_hands_unplug.py (the real binary on two emulated serial gloves).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/model_file.hpp"
#include "hand_run.hpp"
#include "steady_glove.hpp"

namespace glovebridge::bridge {

namespace {

using testing::SteadyGlove;
using testing::temp_path;

float index_mcp(bridge::HandRun& h) {
  EXPECT_TRUE(h.pipe().turn(0));
  return static_cast<float>(core::to_double(h.pipe().last_output().angle[3]));
}

}  // namespace

TEST(TwoHands, EachHandsModelComesFromItsOwnLineFirst) {
  const hal::Board b = hal::parse_board(
      "board b\nsource x hand=left\nsource y hand=right\nset model=all.gbm left_model=l.gbm\n",
      "b.board");
  bridge::ModelChoice none;
  EXPECT_EQ(bridge::model_path_for(b, core::Hand::left, none), "l.gbm");
  EXPECT_EQ(bridge::model_path_for(b, core::Hand::right, none), "all.gbm");
  bridge::ModelChoice cli{"cli.gbm", "", "r.gbm"};
  EXPECT_EQ(bridge::model_path_for(b, core::Hand::left, cli),
            "cli.gbm");  // --model beats the board
  EXPECT_EQ(bridge::model_path_for(b, core::Hand::right, cli), "r.gbm");
  const hal::Board one = hal::parse_board("board b\nsource x\n", "b.board");
  EXPECT_EQ(bridge::model_path_for(one, core::Hand::right, none), "");  // the compiled-in model
}

// A model named by the board that does not load names the board's line
// (issue 25: the message named only the model file).
TEST(TwoHands, AModelFromTheBoardThatFailsNamesTheBoardLine) {
  const hal::Board b = hal::parse_board(
      "board b\nsource x hand=left\nsource y hand=right\n\nset left_model=/no/such/l.gbm\n"
      "set model=/no/such/all.gbm\n",
      "b.board");
  std::string where = "stale";
  bridge::ModelChoice none;
  EXPECT_EQ(bridge::model_path_for(b, core::Hand::left, none, &where), "/no/such/l.gbm");
  EXPECT_EQ(where, "b.board:5: set left_model=/no/such/l.gbm");
  const std::string path = bridge::model_path_for(b, core::Hand::right, none, &where);
  EXPECT_EQ(where, "b.board:6: set model=/no/such/all.gbm");
  try {
    bridge::HandRun run(core::Hand::right, path, "default", true, where);
    FAIL() << "a missing model file loaded";
  } catch (const std::exception& e) {
    EXPECT_EQ(std::string(e.what()),
              "b.board:6: set model=/no/such/all.gbm: /no/such/all.gbm: "
              "cannot open: No such file or directory");
  }
  bridge::ModelChoice cli{"cli.gbm", "", ""};
  EXPECT_EQ(bridge::model_path_for(b, core::Hand::right, cli, &where), "cli.gbm");
  EXPECT_EQ(where, "");  // --model: the user typed it, no board line to name
}

TEST(TwoHands, EachHandRunsItsOwnModelAndReloadsAlone) {
  // The left hand's file: the default model with its own calibration (eq. 4).
  model::ModelSpec spec = model::default_model();
  for (auto& g : spec.calibration.gain) g *= 0.8;
  const std::string left_file = temp_path("left-hand.gbm");
  model::write_model_file(left_file, spec);

  bridge::HandRun left(core::Hand::left, left_file, "default", true);
  bridge::HandRun right(core::Hand::right, "", "default", true);
  left.start(std::make_unique<SteadyGlove>());
  right.start(std::make_unique<SteadyGlove>());
  EXPECT_EQ(left.label(), "left hand: ");
  EXPECT_EQ(left.pipe().hand(), core::Hand::left);
  const float l0 = index_mcp(left), r0 = index_mcp(right);
  EXPECT_GT(std::abs(l0 - r0), 1.0f) << "the left hand's calibration did not change its angles";

  // The left hand's file now has the default calibration: after its reload the
  // two hands agree; the right hand never reloaded.
  model::write_model_file(left_file, model::default_model());
  left.request_reload();
  std::ostringstream log;
  for (int i = 0; i < 6000 && log.str().find("model reloaded") == std::string::npos; ++i) {
    left.poll_reload(log);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // the loader's thread reads it
  }
  ASSERT_NE(log.str().find("glovebridge: left hand: model reloaded"), std::string::npos)
      << log.str();
  EXPECT_NEAR(index_mcp(left), index_mcp(right), 0.01f);
  EXPECT_EQ(left.pipe().stats().model_reloads, 1u);
  EXPECT_EQ(right.pipe().stats().model_reloads, 0u);
}

}  // namespace glovebridge::bridge
