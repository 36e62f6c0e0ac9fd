// The frames and the meta object the page parses are valid JSON with the
// values of the pose; names with quotes stay valid.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "glovebridge/hal/outputs/web_codec.hpp"
#include "glovebridge/hal/outputs/web_server.hpp"

namespace glovebridge::hal::outputs {
namespace {

TEST(WebCodec, FrameCarriesThePose) {
  hal::Pose p;
  p.seq = 42;
  p.t_us = 1'500'000;
  for (int j = 0; j < hal::kJoints; ++j) p.angle_deg[j] = 1.25f * j - 3;
  p.motion_count = 3;
  p.ratio = {0.5f, 0.25f, 0.25f};
  p.status = hal::kStatusSourceOk | hal::kStatusClamped;
  const auto j = nlohmann::json::parse(web_frame_json(p));
  EXPECT_EQ(j["seq"], 42);
  EXPECT_DOUBLE_EQ(j["t"].get<double>(), 1.5);
  ASSERT_EQ(j["a"].size(), 15u);
  for (int k = 0; k < hal::kJoints; ++k) EXPECT_NEAR(j["a"][k].get<double>(), 1.25 * k - 3, 0.005);
  ASSERT_EQ(j["r"].size(), 3u);
  EXPECT_NEAR(j["r"][0].get<double>(), 0.5, 1e-4);
  EXPECT_EQ(j["s"], 9);
  EXPECT_EQ(j["hand"], "right");
  p.hand = core::Hand::left;  // a two-glove board's other hand: the page draws it apart
  EXPECT_EQ(nlohmann::json::parse(web_frame_json(p))["hand"], "left");
}

TEST(WebCodec, MetaNamesJointsAndMotionsAndEscapes) {
  const auto j = nlohmann::json::parse(web_meta_json("my \"left\" glove\\", {"grip", "pinch"}));
  EXPECT_EQ(j["title"], "my \"left\" glove\\");
  ASSERT_EQ(j["joints"].size(), 15u);
  EXPECT_EQ(j["joints"][0], "thumb_cmc");
  EXPECT_EQ(j["joints"][14], "little_dip");
  EXPECT_EQ(j["motions"], nlohmann::json::array({"grip", "pinch"}));
}

TEST(WebListen, ParsesHostAndPortAndRefusesNonsense) {
  std::string host = "127.0.0.1";
  int port = 8075;
  parse_listen("0.0.0.0:9000", host, port);
  EXPECT_EQ(host, "0.0.0.0");
  EXPECT_EQ(port, 9000);
  parse_listen(":8081", host, port);
  EXPECT_EQ(host, "127.0.0.1");
  EXPECT_EQ(port, 8081);
  parse_listen("[::1]:8082", host, port);
  EXPECT_EQ(host, "::1");
  EXPECT_THROW(parse_listen("localhost:http", host, port), std::invalid_argument);
  EXPECT_THROW(parse_listen("localhost:70000", host, port), std::invalid_argument);
  EXPECT_THROW(parse_listen("", host, port), std::invalid_argument);
}

}  // namespace
}  // namespace glovebridge::hal::outputs
