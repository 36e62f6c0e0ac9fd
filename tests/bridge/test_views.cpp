#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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
