// Debouncing, LED patterns, the terminal button, and libgpiod's honest failure
// on a machine without GPIO chips (the qemu stage runs the real lines).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <string>

#include "glovebridge/hal/inputs/button_led.hpp"
#include "glovebridge/hal/inputs/gpio_line.hpp"

namespace glovebridge::hal::inputs {

TEST(Debouncer, BouncesShorterThanTheSettleTimeAreOnePress) {
  Debouncer d(20000);
  // A press that bounces for 3 ms.
  for (std::uint64_t t : {1000u, 1500u, 2200u, 3000u, 4000u}) d.edge(t);
  EXPECT_FALSE(d.sample(10000, true));  // still settling
  ASSERT_EQ(*d.sample_at(), 24000u);
  auto ev = d.sample(24000, true);
  ASSERT_TRUE(ev);
  EXPECT_TRUE(ev->pressed);
  EXPECT_FALSE(d.sample_at());
  // The release, also bouncy.
  d.edge(100000);
  d.edge(101000);
  ev = d.sample(121000, false);
  ASSERT_TRUE(ev);
  EXPECT_FALSE(ev->pressed);
}

TEST(Debouncer, GlitchThatComesBackIsNoEvent) {
  Debouncer d(5000, false);
  d.edge(0);
  d.edge(300);  // a spike up and down again
  EXPECT_FALSE(d.sample(6000, false));
  EXPECT_FALSE(d.level());
}

TEST(LedPattern, PatternsAreDistinct) {
  // Sample each pattern every 10 ms over 4 s; the on/off sequences must differ,
  // and the step pattern must blink the step number per cycle.
  auto trace = [](LedPattern p, int step) {
    std::string s;
    for (std::uint64_t ms = 0; ms < 4000; ms += 10) s += led_level(p, step, ms * 1000) ? '1' : '0';
    return s;
  };
  std::set<std::string> seen;
  for (auto p : {LedPattern::off, LedPattern::running, LedPattern::capturing, LedPattern::fault})
    seen.insert(trace(p, 0));
  for (int step = 1; step <= 5; ++step) seen.insert(trace(LedPattern::calibrate_step, step));
  EXPECT_EQ(seen.size(), 9u);
  auto rising_edges = [](const std::string& s, std::size_t from, std::size_t to) {
    int n = 0;
    for (std::size_t i = from + 1; i < to; ++i) n += s[i] == '1' && s[i - 1] == '0';
    return n + (s[from] == '1' ? 1 : 0);
  };
  for (int step = 1; step <= 5; ++step) {
    const std::string s = trace(LedPattern::calibrate_step, step);
    const std::size_t cycle = static_cast<std::size_t>(step * 30 + 100);  // in 10 ms samples
    EXPECT_EQ(rising_edges(s, 0, cycle), step) << step;
  }
  EXPECT_EQ(rising_edges(trace(LedPattern::running, 0), 0, 100), 1);
  EXPECT_EQ(rising_edges(trace(LedPattern::fault, 0), 0, 100), 5);
}

namespace {
struct RecordingLed : StatusLed {
  std::vector<bool> sets;
  void set(bool on) override { sets.push_back(on); }
  std::string describe() const override { return "recording"; }
};
}  // namespace

TEST(LedDriver, WritesOnlyChanges) {
  RecordingLed led;
  LedDriver d(&led);
  d.show(LedPattern::running);
  for (std::uint64_t ms = 0; ms < 2000; ms += 5) d.update(ms * 1000);
  EXPECT_EQ(led.sets, (std::vector<bool>{true, false, true, false}));
}

TEST(TerminalButton, EachLineIsAPressThenARelease) {
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  TerminalButton b(p[0]);
  EXPECT_FALSE(b.wait(10));
  ASSERT_EQ(::write(p[1], "\n", 1), 1);
  auto ev = b.wait(100);
  ASSERT_TRUE(ev);
  EXPECT_TRUE(ev->pressed);
  ev = b.wait(0);
  ASSERT_TRUE(ev);
  EXPECT_FALSE(ev->pressed);
  ::close(p[1]);
  EXPECT_FALSE(b.wait(10));  // end of input: no more presses, no spin
  ::close(p[0]);
}

TEST(GpioLine, MissingChipIsAClearErrorNamingTheBoardLine) {
  // No GPIO chips here; this checks the error path of the real libgpiod calls,
  // from a board file's line (issue 25: the message named no line).
  const auto board = parse_board(
      "board t\nsource x\ngpio button chip=gpiochip-that-does-not-exist line=17\n", "t.board");
  const GpioLineConfig c = parse_gpio_entry(*board.all("gpio").front());
  for (const bool led : {false, true}) {
    try {
      if (led)
        GpioLed l(c);
      else
        GpioButton b(c);
      FAIL() << "opened a chip that does not exist";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "t.board:3: gpio chip 'gpiochip-that-does-not-exist': " +
                                           std::string(std::strerror(ENOENT)));
    }
  }
}

TEST(GpioLine, EntryParsing) {
  auto b = parse_board(
      "board t\nsource x\ngpio button chip=gpiochip1 line=BUTTON active_low=yes bias=pull-up "
      "debounce_ms=40\n"
      "gpio led line=27\ngpio button line=1 bias=sideways\ngpio led line=1 debounce_ms=3\n"
      "gpio button chip=gpiochip0\n",
      "t.board");
  auto c = parse_gpio_entry(b.entries[1]);
  EXPECT_EQ(c.chip, "gpiochip1");
  EXPECT_EQ(c.line, "BUTTON");
  EXPECT_TRUE(c.active_low);
  EXPECT_EQ(c.bias, "pull-up");
  EXPECT_EQ(c.debounce_ms, 40);
  EXPECT_EQ(parse_gpio_entry(b.entries[2]).chip, "gpiochip0");
  auto msg = [&](std::size_t i) {
    try {
      parse_gpio_entry(b.entries[i]);
    } catch (const BoardError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(msg(3),
            "t.board:5: gpio button: bias=sideways is not one of as-is disable pull-up pull-down");
  EXPECT_EQ(msg(4), "t.board:6: gpio led: unknown option debounce_ms=");
  EXPECT_EQ(msg(5), "t.board:7: gpio button: missing line=");
}

}  // namespace glovebridge::hal::inputs
