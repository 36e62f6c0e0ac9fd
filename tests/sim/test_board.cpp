#include <gtest/gtest.h>

#include "glovebridge/hal/board.hpp"

using glovebridge::hal::BoardError;
using glovebridge::hal::parse_board;

namespace {
std::string error_of(const std::string& text) {
  try {
    parse_board(text, "b.board");
  } catch (const BoardError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Board, ParsesEntriesOptionsAndQuotes) {
  const auto b = parse_board(
      "# comment\nboard rpi4\ndescription  A board  \nsource 5dt-usb-hidraw vendor=0x5d70 "
      "product=16\nsink can interface=can0 # trailing\nset model=\"/etc/glovebridge/my "
      "model.gbm\"\n",
      "b.board");
  EXPECT_EQ(b.name, "rpi4");
  EXPECT_EQ(b.description, "A board");
  EXPECT_EQ(b.source().type, "5dt-usb-hidraw");
  EXPECT_EQ(b.source().get_int("vendor", 0), 0x5d70);
  EXPECT_EQ(b.source().line, 4);
  EXPECT_EQ(b.all("sink").size(), 1u);
  EXPECT_EQ(b.setting("model").value(), "/etc/glovebridge/my model.gbm");
}

TEST(Board, BadFilesAreRefusedWithLineAndReason) {
  EXPECT_EQ(error_of(""), "b.board: empty board file (no 'board NAME' line)");
  EXPECT_EQ(error_of("source sim-synthetic\n"), "b.board:1: the first line must be 'board NAME'");
  EXPECT_EQ(error_of("board x\nsoruce sim\n"), "b.board:2: unknown keyword 'soruce'");
  EXPECT_EQ(error_of("board x\nsource a\nsource b\n"), "b.board:3: a board has exactly one source");
  EXPECT_EQ(error_of("board x\nsource a rate\n"), "b.board:2: expected key=value, got 'rate'");
  EXPECT_EQ(error_of("board x\nsource a k=1 k=2\n"), "b.board:2: option k= given twice");
  EXPECT_EQ(error_of("board x\nadc pinky channel=0\nsource a\n"),
            "b.board:2: adc: 'pinky' is not a finger (thumb index middle ring little)");
  EXPECT_EQ(error_of("board x\nsink json\n"), "b.board: no 'source' line");
  EXPECT_EQ(error_of("board x\nsource a p=\"open\n"), "b.board:2: unterminated quote");
}

TEST(Board, TypedOptionsNameTheLine) {
  const auto b = parse_board("board x\n\nsource sim rate_hz=fast\n", "b.board");
  EXPECT_THROW(b.source().get_double("rate_hz", 1), BoardError);
  try {
    b.source().check_keys({"noise_deg"});
    FAIL();
  } catch (const BoardError& e) {
    EXPECT_EQ(std::string(e.what()), "b.board:3: source sim: unknown option rate_hz=");
  }
}
