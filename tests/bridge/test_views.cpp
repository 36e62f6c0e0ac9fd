#include <gtest/gtest.h>

#include <charconv>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "glovebridge/model/model_spec.hpp"
#include "json_sink.hpp"
#include "live_view.hpp"

using namespace glovebridge;

TEST(JsonLines, OnePoseIsOneValidObject) {
  hal::Pose p;
  p.seq = 7;
  p.t_us = 1500000;
  for (int j = 0; j < 15; ++j) p.angle_deg[j] = j * 1.5f;
  p.motion_count = 2;
  p.ratio[0] = 0.25f;
  p.ratio[1] = 0.75f;
  p.status = hal::kStatusSourceOk;
  const auto j = nlohmann::json::parse(bridge::pose_json(p, {"grip", "pinch"}));
  EXPECT_EQ(j["seq"], 7);
  EXPECT_DOUBLE_EQ(j["t"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["angles"]["little_dip"].get<double>(), 21.0);
  EXPECT_DOUBLE_EQ(j["ratios"]["pinch"].get<double>(), 0.75);
  EXPECT_EQ(j["status"], 1);
  EXPECT_EQ(j["hand"], "right");
  p.hand = core::Hand::left;  // a two-glove board's other hand
  EXPECT_EQ(nlohmann::json::parse(bridge::pose_json(p, {"grip", "pinch"}))["hand"], "left");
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
    bridge::append_pose_json(s, p, names);
    ASSERT_EQ(s, "prefix" + expected_line(p, names)) << i;
    std::vector<char> buf(bridge::pose_json_room(names));
    char* end = bridge::write_pose_json(buf.data(), p, names);
    ASSERT_EQ(std::string(buf.data(), static_cast<std::size_t>(end - buf.data())),
              expected_line(p, names))
        << i;
  }
}

TEST(LiveView, ShowsEveryFingerAndTheMix) {
  hal::Pose p;
  p.motion_count = 3;
  p.ratio = {0.5f, 0.3f, 0.2f};
  p.angle_deg[3] = 55;
  const std::string s = bridge::render_live_view(p, {"grip", "pinch", "clamp"}, "t");
  for (const char* word : {"thumb", "index", "middle", "ring", "little", "grip  50%", "55.0"})
    EXPECT_NE(s.find(word), std::string::npos) << word << "\n" << s;
  EXPECT_NE(s.find("-> grip"), std::string::npos) << "the recognised motion is named\n" << s;
  p.ratio = {0.2f, 0.3f, 0.5f};
  EXPECT_NE(bridge::render_live_view(p, {"grip", "pinch", "clamp"}, "t").find("-> clamp"),
            std::string::npos);
}
