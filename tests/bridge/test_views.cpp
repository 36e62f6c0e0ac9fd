#include <gtest/gtest.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <charconv>
#include <csignal>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "glovebridge/hal/outputs/json_sink.hpp"
#include "glovebridge/hal/outputs/live_view_layout.hpp"
#include "glovebridge/hal/outputs/terminal.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::hal::outputs {

TEST(JsonLines, OnePoseIsOneValidObject) {
  hal::Pose p;
  p.seq = 7;
  p.t_us = 1500000;
  for (int j = 0; j < 15; ++j) p.angle_deg[j] = j * 1.5f;
  p.motion_count = 2;
  p.ratio[0] = 0.25f;
  p.ratio[1] = 0.75f;
  p.status = hal::kStatusSourceOk;
  const auto j = nlohmann::json::parse(hal::outputs::pose_json(p, {"grip", "pinch"}));
  EXPECT_EQ(j["seq"], 7);
  EXPECT_DOUBLE_EQ(j["t"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["angles"]["little_dip"].get<double>(), 21.0);
  EXPECT_DOUBLE_EQ(j["ratios"]["pinch"].get<double>(), 0.75);
  EXPECT_EQ(j["status"], 1);
  EXPECT_EQ(j["hand"], "right");
  p.hand = core::Hand::left;  // a two-glove board's other hand
  EXPECT_EQ(nlohmann::json::parse(hal::outputs::pose_json(p, {"grip", "pinch"}))["hand"], "left");
}

namespace {

// The line as docs/OUTPUTS.md describes it, spelled the slow, obvious way:
// std::to_chars' fixed digits (printf's), keys in order. The sink's direct
// writer must give exactly these characters.
std::string num(double v, int decimals) {
  if (!std::isfinite(v)) v = 0;
  char buf[400];
  return std::string(
      buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals).ptr);
}

std::string expected_line(const hal::Pose& p, const std::vector<std::string>& motions) {
  std::string s = "{\"seq\":" + std::to_string(p.seq) + ",\"t\":" + num(p.t_us / 1e6, 6) +
                  ",\"hand\":\"" + (p.hand == core::Hand::left ? "left" : "right") + "\"";
  s += ",\"angles\":{";
  for (int j = 0; j < hal::kJoints; ++j)
    s += std::string(j ? "," : "") + "\"" + model::kJointNames[j] + "\":" + num(p.angle_deg[j], 2);
  s += "},\"ratios\":{";
  for (int m = 0; m < p.motion_count; ++m)
    s += std::string(m ? "," : "") + "\"" +
         (m < static_cast<int>(motions.size()) ? motions[m] : "motion" + std::to_string(m)) +
         "\":" + num(p.ratio[m], 4);
  s += "},\"curl\":{";
  for (int f = 0; f < model::kFingers; ++f) {
    const double c = (static_cast<double>(p.joint_curl[3 * f]) + p.joint_curl[3 * f + 1] +
                      p.joint_curl[3 * f + 2]) /
                     3;
    s += std::string(f ? "," : "") + "\"" + model::kFingerNames[f] + "\":" + num(c, 4);
  }
  s += "},\"fingers\":{";
  for (int f = 0; f < model::kFingers; ++f)
    s += std::string(f ? "," : "") + "\"" + model::kFingerNames[f] + "\":" +
         ((p.fingers_open >> f & 1)     ? "\"open\""
          : (p.fingers_closed >> f & 1) ? "\"closed\""
                                        : "\"between\"");
  const auto b = [&](unsigned bit) { return std::string(p.buttons & bit ? "true" : "false"); };
  s += "},\"gesture\":" + std::to_string(p.gesture) + ",\"grab\":" + b(hal::kButtonGrab) +
       ",\"pinch\":" + b(hal::kButtonPinch) + ",\"trigger\":" + b(hal::kButtonTrigger) +
       ",\"status\":" + std::to_string(p.status) + "}";
  return s;
}

}  // namespace

TEST(JsonLines, TheLineIsExactlyItsDocumentedText) {
  std::mt19937 rng(20261223);
  std::uniform_real_distribution<float> angle(-200.0f, 200.0f), unit(0.0f, 1.0f);
  std::uniform_int_distribution<int> count(0, hal::kMaxMotionsOut), byte(0, 255), gesture(-1, 31);
  std::uniform_int_distribution<std::uint64_t> time(0, 4'000'000'000'000ull);
  const std::vector<std::string> names = {"grip", "pinch", "a_much_longer_motion_name_than_usual"};
  for (int i = 0; i < 20000; ++i) {
    hal::Pose p;
    p.seq = static_cast<std::uint32_t>(rng());
    p.t_us = i % 7 == 0 ? static_cast<std::uint64_t>(i) : time(rng);
    for (auto& a : p.angle_deg) a = i % 5 == 0 ? std::round(angle(rng) * 2) / 2 : angle(rng);
    p.motion_count = static_cast<std::uint8_t>(count(rng));
    for (auto& r : p.ratio) r = unit(rng);
    for (auto& c : p.joint_curl) c = i % 3 == 0 ? 1.0f : unit(rng);
    p.fingers_open = static_cast<std::uint8_t>(byte(rng) & 0x1f);
    p.fingers_closed = static_cast<std::uint8_t>(byte(rng) & 0x1f & ~p.fingers_open);
    p.gesture = static_cast<std::int8_t>(gesture(rng));
    p.buttons = static_cast<std::uint8_t>(byte(rng) & 7);
    p.status = static_cast<std::uint8_t>(byte(rng));
    p.hand = i % 2 ? core::Hand::left : core::Hand::right;
    std::string s = "prefix";  // appends, never replaces
    hal::outputs::append_pose_json(s, p, names);
    ASSERT_EQ(s, "prefix" + expected_line(p, names)) << i;
    std::vector<char> buf(hal::outputs::pose_json_room(names));
    char* end = hal::outputs::write_pose_json(buf.data(), p, names);
    ASSERT_EQ(std::string(buf.data(), static_cast<std::size_t>(end - buf.data())),
              expected_line(p, names))
        << i;
  }
}

namespace {

const std::vector<std::string> kShippedMotions = {"grip/screwdriver", "harness/harness_tied",
                                                  "harness/harness_untied", "pinch/ziptie",
                                                  "scissors/scissors"};

hal::Pose mixed_pose(core::Hand hand) {
  hal::Pose p;
  p.seq = 1234;
  p.hand = hand;
  p.status = hal::kStatusSourceOk | hal::kStatusDefaultModel;
  p.motion_count = 5;
  p.ratio = {0.1f, 0.15f, 0.3f, 0.2f, 0.25f};
  p.angle_deg[3] = 55;
  p.gesture = 2;
  p.buttons = hal::kButtonGrab;
  return p;
}

hal::outputs::LiveViewContent content(std::vector<core::Hand> hands, std::string url = "") {
  hal::outputs::LiveViewContent c;
  c.title = "glovebridge sim";
  c.web_url = std::move(url);
  c.motions = kShippedMotions;
  c.hands = hands;
  for (const core::Hand h : hands) c.last[static_cast<std::size_t>(h)] = mixed_pose(h);
  return c;
}

// How many lines start with `prefix` (after a side-by-side separator too).
int lines_with(const hal::outputs::LiveViewFrame& f, const std::string& text) {
  int n = 0;
  for (const auto& l : f.lines)
    for (std::size_t at = l.find(text); at != std::string::npos; at = l.find(text, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(LiveView, TheMixIsByKeyMotionWithItsLeadingVariant) {
  const auto mix = hal::outputs::mix_by_key_motion(mixed_pose(core::Hand::right), kShippedMotions);
  ASSERT_EQ(mix.size(), 4u);
  EXPECT_EQ(mix[1].key, "harness");
  EXPECT_NEAR(mix[1].share, 0.45, 1e-6) << "tied 15% + untied 30%";
  EXPECT_EQ(mix[1].leading_variant, "harness_untied");
  EXPECT_EQ(mix[3].key, "scissors");
  EXPECT_EQ(mix[3].leading_variant, "") << "a variant named as its key is not repeated";
}

TEST(LiveView, EveryLineFitsAndEverythingShowsFrom60x20) {
  for (const auto& hands :
       {std::vector<core::Hand>{core::Hand::right}, {core::Hand::right, core::Hand::left}}) {
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{
             {60, 20}, {80, 24}, {110, 30}, {120, 40}, {123, 20}, {200, 50}}) {
      const auto c = content(hands, "http://127.0.0.1:8075/");
      const auto f = hal::outputs::layout_live_view(c, w, h);
      const std::string at =
          std::to_string(w) + "x" + std::to_string(h) + " hands " + std::to_string(hands.size());
      ASSERT_FALSE(f.compact) << at;
      EXPECT_LE(static_cast<int>(f.lines.size()), h) << at;
      for (const auto& l : f.lines) EXPECT_LE(static_cast<int>(l.size()), w) << at << ": " << l;
      EXPECT_EQ(f.lines[0].rfind("glovebridge sim   frame 1234   web http://127.0.0.1:8075/", 0),
                0u)
          << at;
      const int n = static_cast<int>(hands.size());
      for (const char* finger :
           {"thumb  cmc", "index  mcp", "middle mcp", "ring   mcp", "little mcp"})
        EXPECT_EQ(lines_with(f, finger), n) << at << " " << finger;
      EXPECT_EQ(lines_with(f, "right hand: glove-ok default-model"), 1) << at;
      EXPECT_EQ(lines_with(f, "left hand:"), n - 1) << at;
      EXPECT_EQ(lines_with(f, "gesture 2  grab yes  pinch no"), n) << at;
      EXPECT_EQ(lines_with(f, "> harness   45%"), n) << at << ": the variants summed, leading";
      EXPECT_EQ(lines_with(f, "untied"), n) << at << ": the leading variant named";
      for (const char* key : {"  grip     ", "  pinch    ", "  scissors "})
        EXPECT_EQ(lines_with(f, key), n) << at;
      // Side by side once two 60-column blocks fit.
      EXPECT_EQ(f.lines[1].find(" | left hand:") != std::string::npos, n == 2 && w >= 123) << at;
    }
  }
}

TEST(LiveView, BelowOrWithoutCursorMovesOneCompactLine) {
  const auto c = content({core::Hand::right, core::Hand::left});
  const std::string whole =
      "glovebridge sim frame 1234 | R ok harness 45% g2 grab | L ok harness 45% g2 grab";
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{59, 40}, {200, 19}, {40, 10}}) {
    const auto f = hal::outputs::layout_live_view(c, w, h);
    ASSERT_TRUE(f.compact) << w << "x" << h;
    ASSERT_EQ(f.lines.size(), 1u);
    EXPECT_EQ(f.lines[0], whole.substr(0, static_cast<std::size_t>(w))) << w << "x" << h;
  }
  const auto f = hal::outputs::layout_live_view(c, 200, 50, false);
  EXPECT_TRUE(f.compact) << "a terminal that cannot move the cursor";
  EXPECT_EQ(f.lines[0], whole);
}

TEST(LiveView, ExtremePosesAndLongNamesStillFit) {
  auto c = content({core::Hand::right, core::Hand::left});
  c.motions.clear();
  for (int m = 0; m < hal::kMaxMotionsOut; ++m)
    c.motions.push_back("a_very_long_key_motion_" + std::to_string(m) + "/variant_name_" +
                        std::to_string(m));
  for (auto& p : c.last) {
    p->motion_count = 255;
    p->angle_deg.fill(-3.0e38f);
    p->ratio.fill(1.0e30f);
    p->status = 0xff;
    p->gesture = -128;
    p->buttons = 7;
  }
  for (int w = 1; w <= 210; w += 11)
    for (int h = 1; h <= 55; h += 6) {
      const auto f = hal::outputs::layout_live_view(c, w, h);
      EXPECT_LE(static_cast<int>(f.lines.size()), std::max(h, 1));
      for (const auto& l : f.lines) EXPECT_LE(static_cast<int>(l.size()), w) << w << "x" << h;
    }
}

namespace {

// A terminal for the Terminal class: a real pty of the given size.
struct Pty {
  int master = -1, slave = -1;
  Pty(int columns, int rows) {
    winsize w{};
    w.ws_col = static_cast<unsigned short>(columns);
    w.ws_row = static_cast<unsigned short>(rows);
    if (::openpty(&master, &slave, nullptr, nullptr, &w) != 0) master = slave = -1;
  }
  ~Pty() {
    for (int fd : {master, slave})
      if (fd >= 0) ::close(fd);
  }
};

// $TERM for one scope.
struct TermIs {
  std::string old;
  bool had;
  explicit TermIs(const char* term) : had(std::getenv("TERM") != nullptr) {
    if (had) old = std::getenv("TERM");
    ::setenv("TERM", term, 1);
  }
  ~TermIs() {
    if (had)
      ::setenv("TERM", old.c_str(), 1);
    else
      ::unsetenv("TERM");
  }
};

}  // namespace

TEST(Terminal, SequencesAndSizeFromTerminfoAndTheKernel) {
  Pty pty(100, 30);
  ASSERT_GE(pty.slave, 0);
  {
    TermIs term("xterm");
    const hal::outputs::Terminal t(pty.slave);
    ASSERT_TRUE(t.can_address());
    EXPECT_EQ(t.move_to(3, 4), "\x1b[4;5H") << "terminfo's cup for xterm, 1-based";
    EXPECT_EQ(t.clear_to_line_end(), "\x1b[K");
    EXPECT_EQ(t.size().columns, 100);
    EXPECT_EQ(t.size().rows, 30);
    winsize w{};
    w.ws_col = 61;
    w.ws_row = 21;
    ASSERT_EQ(::ioctl(pty.master, TIOCSWINSZ, &w), 0);
    EXPECT_EQ(t.size().columns, 61) << "read again, not remembered";
    EXPECT_EQ(t.size().rows, 21);
  }
  {
    TermIs term("dumb");
    EXPECT_FALSE(hal::outputs::Terminal(pty.slave).can_address()) << "TERM=dumb has no cup";
  }
  {
    TermIs term("no-such-terminal-glovebridge");
    EXPECT_FALSE(hal::outputs::Terminal(pty.slave).can_address());
  }
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  {
    TermIs term("xterm");
    const hal::outputs::Terminal t(p[1]);
    EXPECT_FALSE(t.can_address()) << "not a terminal";
    EXPECT_EQ(t.size().columns, 80);
  }
  ::close(p[0]);
  ::close(p[1]);
}

TEST(Terminal, ResizeWatchCountsSigwinch) {
  const hal::outputs::ResizeWatch watch;
  const std::uint32_t before = watch.resizes();
  ASSERT_EQ(::raise(SIGWINCH), 0);  // delivered before raise returns (this thread)
  EXPECT_EQ(watch.resizes(), before + 1);
}

}  // namespace glovebridge::hal::outputs
