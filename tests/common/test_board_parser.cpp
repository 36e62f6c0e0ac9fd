#include <gtest/gtest.h>

#include <cstdint>

#include "glovebridge/hal/board.hpp"

namespace glovebridge::hal {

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
  EXPECT_EQ(b.source().get_int("vendor", 0, 0, 0xFFFF), 0x5d70);
  EXPECT_EQ(b.source().line, 4);
  EXPECT_EQ(b.all("sink").size(), 1u);
  EXPECT_EQ(b.setting("model").value(), "/etc/glovebridge/my model.gbm");
}

TEST(Board, BadFilesAreRefusedWithLineAndReason) {
  EXPECT_EQ(error_of(""), "b.board: empty board file (no 'board NAME' line)");
  EXPECT_EQ(error_of("source sim-synthetic\n"), "b.board:1: the first line must be 'board NAME'");
  EXPECT_EQ(error_of("board x\nsoruce sim\n"), "b.board:2: unknown keyword 'soruce'");
  EXPECT_EQ(error_of("board x\nsource a\nsource b\n"),
            "b.board:2: two sources: say which hand this one is (hand=left or hand=right)");
  EXPECT_EQ(error_of("board x\nsource a hand=left\nsource b\n"),
            "b.board:3: two sources: say which hand this one is (hand=left or hand=right)");
  EXPECT_EQ(error_of("board x\nsource a hand=left\nsource b hand=left\n"),
            "b.board:3: both sources are the left hand");
  EXPECT_EQ(error_of("board x\nsource a hand=left\nsource b hand=right\nsource c hand=right\n"),
            "b.board:4: a board has one source per hand, two at most");
  EXPECT_EQ(error_of("board x\nsource a hand=both\n"),
            "b.board:2: source a: hand=both is not left or right");
  EXPECT_EQ(error_of("board x\nsource a rate\n"), "b.board:2: expected key=value, got 'rate'");
  EXPECT_EQ(error_of("board x\nsource a k=1 k=2\n"), "b.board:2: option k= given twice");
  EXPECT_EQ(error_of("board x\nadc pinky channel=0\nsource a\n"),
            "b.board:2: adc: 'pinky' is not a finger (thumb index middle ring little)");
  EXPECT_EQ(error_of("board x\nsink json\n"), "b.board: no 'source' line");
  EXPECT_EQ(error_of("board x\nsource a p=\"open\n"), "b.board:2: unterminated quote");
}

TEST(Board, TypedOptionsNameTheLine) {
  const auto b = parse_board("board x\n\nsource sim rate_hz=fast\n", "b.board");
  EXPECT_THROW(b.source().get_double("rate_hz", 1, 1, 100), BoardError);
  try {
    b.source().check_keys({"noise_deg"});
    FAIL();
  } catch (const BoardError& e) {
    EXPECT_EQ(std::string(e.what()), "b.board:3: source sim: unknown option rate_hz=");
  }
}

TEST(Board, TypedGettersReadOneDialectAndRefuseOutOfRange) {
  const auto b = parse_board(
      "board x\nsource sim on=yes off=no one=1 n=-7 hex=0x1f big=4294967297 half=0.5 "
      "nan=nan u=18446744073709551615\n",
      "b.board");
  const BoardEntry& e = b.source();
  auto refusal = [](auto&& get) {
    try {
      get();
    } catch (const BoardError& ex) {
      return std::string(ex.what());
    }
    return std::string("accepted");
  };
  EXPECT_TRUE(e.get_bool("on", false));
  EXPECT_FALSE(e.get_bool("off", true));
  EXPECT_TRUE(e.get_bool("absent", true));
  EXPECT_EQ(refusal([&] { return e.get_bool("one", false); }),
            "b.board:2: source sim: one=1 is not yes or no");
  EXPECT_EQ(e.get_int("n", 0, -10, 10), -7);
  EXPECT_EQ(e.get_int("hex", 0, 0, 31), 31);
  EXPECT_EQ(e.get_int("absent", 1234, 0, 1), 1234);  // the code's own default is not checked
  EXPECT_EQ(refusal([&] { return e.get_int("hex", 0, 0, 30); }),
            "b.board:2: source sim: hex=0x1f is out of range 0..30");
  EXPECT_EQ(refusal([&] { return e.get_int("big", 0, 0, 2147483647L); }),
            "b.board:2: source sim: big=4294967297 is out of range 0..2147483647");
  EXPECT_EQ(refusal([&] { return e.get_int("half", 0, 0, 1); }),
            "b.board:2: source sim: half=0.5 is not an integer");
  EXPECT_EQ(e.get_unsigned("u", 0, UINT64_MAX), UINT64_MAX);
  EXPECT_EQ(refusal([&] { return e.get_unsigned("n", 0, 10); }),
            "b.board:2: source sim: n=-7 is not a non-negative integer");
  EXPECT_DOUBLE_EQ(e.get_double("half", 0, 0, 1), 0.5);
  EXPECT_EQ(refusal([&] { return e.get_double("half", 0, 1, 2); }),
            "b.board:2: source sim: half=0.5 is out of range 1..2");
  EXPECT_EQ(refusal([&] { return e.get_double("nan", 0, -1e9, 1e9); }),
            "b.board:2: source sim: nan=nan is not a finite number");
}

}  // namespace glovebridge::hal
