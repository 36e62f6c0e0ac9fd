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

std::string source_refusal(const std::string& text) {
  const hal::Board board = hal::parse_board(text, "boards/x.board");
  hal::ManualClock clock;
  try {
    make_source(board, model::default_model(), clock, {});
  } catch (const hal::BoardError& e) {
    return e.what();
  }
  return "";
}

// One registry: a type no part knows, and a key its part does not take, are
// refused with the line, whichever part it would have been.
TEST(Factories, EveryPartsRefusalNamesItsLine) {
  const std::string head = "board x\nsource sim-synthetic\n";
  EXPECT_EQ(sinks_refusal(head + "sink teletype\n", View::json),
            "boards/x.board:3: sink type 'teletype' is not known to this build");
  EXPECT_EQ(sinks_refusal(head + "sink json color=yes\n", View::json),
            "boards/x.board:3: sink json: unknown option color=");
  EXPECT_EQ(sinks_refusal(head + "sink json color=yes\n", View::live),
            "boards/x.board:3: sink json: unknown option color=");
  EXPECT_EQ(sinks_refusal(head + "sink can-log path=/nonexistent/x.log\n", View::json),
            "boards/x.board:3: sink can-log: cannot open /nonexistent/x.log: No such file or "
            "directory");
  EXPECT_EQ(source_refusal("board x\nsource teleport\nsink json\n"),
            "boards/x.board:2: source type 'teleport' is not known to this build");
  EXPECT_EQ(source_refusal("board x\nsource sim-synthetic speed=2\nsink json\n"),
            "boards/x.board:2: source sim-synthetic: unknown option speed=");
  EXPECT_EQ(source_refusal("board x\nsource 5dt-serial model=dg5 device=/dev/null bauds=9600\n"
                           "sink json\n"),
            "boards/x.board:2: source 5dt-serial: unknown option bauds=");
}

TEST(Factories, SinksAreMadeInTheBoardsOrder) {
  const hal::Board board = hal::parse_board(
      "board x\nsource sim-synthetic\nsink can-log path=/dev/null\nsink json\n", "x.board");
  hal::ManualClock clock;
  const auto sinks = make_sinks(board, model::default_model(), View::json, clock);
  ASSERT_EQ(sinks.size(), 2u);
  EXPECT_EQ(sinks[1]->describe(), "JSON lines on stdout");
  EXPECT_TRUE(make_sinks(board, model::default_model(), View::none, clock).size() == 1u);
}

}  // namespace
}  // namespace glovebridge::bridge
