// The bridge's factories (factories.cpp): what a board file makes, and what
// it is refused for, with the whole message.
#include <gtest/gtest.h>

#include <string>

#include "factories.hpp"
#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/clock.hpp"
#include "glovebridge/model/default_model.hpp"

namespace glovebridge::bridge {
namespace {

std::string sinks_refusal(const std::string& text, View view) {
  const hal::Board board = hal::parse_board(text, "boards/x.board");
  hal::ManualClock clock;
  try {
    make_sinks(board, model::default_model(), view, clock);
  } catch (const hal::BoardError& e) {
    return e.what();
  }
  return "";
}

TEST(Factories, ABoardWithoutASinkIsRefused) {
  const std::string no_sink = "board x\nsource sim-synthetic\n";
  for (View v : {View::automatic, View::json, View::live, View::none})
    EXPECT_EQ(sinks_refusal(no_sink, v),
              "boards/x.board: no sink line: the poses would go nowhere (add one, such as 'sink "
              "json'; docs/BOARD_FILES.md lists them)");
  // --view none on a board with a sink, and --view web, which brings its own.
  EXPECT_EQ(sinks_refusal(no_sink + "sink json\n", View::none), "");
}

}  // namespace
}  // namespace glovebridge::bridge
