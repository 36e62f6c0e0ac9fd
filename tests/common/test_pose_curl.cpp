// pose_curl.hpp's finger curl replaced json_sink.cpp's own unclamped double
// mean. Every pose the bridge makes carries the core's Q16 joint curls, k/65536
// for k in 0..65536 (hal/pose_gestures.cpp), so each sum of three of them is
// checked: the JSON line's four decimals come out as they did.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "glovebridge/hal/number_text.hpp"
#include "glovebridge/hal/pose_curl.hpp"

namespace glovebridge::hal {
namespace {

Pose with_finger(int finger, float a, float b, float c) {
  Pose p;
  p.joint_curl[static_cast<std::size_t>(finger * 3)] = a;
  p.joint_curl[static_cast<std::size_t>(finger * 3 + 1)] = b;
  p.joint_curl[static_cast<std::size_t>(finger * 3 + 2)] = c;
  return p;
}

std::string four(double v) {
  std::string s;
  append_fixed(s, v, 4);
  return s;
}

TEST(PoseCurl, TheJsonLinesMeanOfEveryCoreCurlIsUnchanged) {
  long float_differs = 0;
  for (int sum = 0; sum <= 3 * 65536; ++sum) {
    const int k0 = std::min(sum, 65536), k1 = std::min(sum - k0, 65536), k2 = sum - k0 - k1;
    const float a = k0 / 65536.0f, b = k1 / 65536.0f, c = k2 / 65536.0f;
    const Pose p = with_finger(sum % 5, c, a, b);
    // json_sink.cpp before: the double mean of the three floats, unclamped.
    const double old = (static_cast<double>(c) + static_cast<double>(a) + b) / 3;
    ASSERT_EQ(four(finger_curl<double>(p, sum % 5)), four(old)) << sum;
    float_differs += four(finger_curl<float>(p, sum % 5)) != four(old);
  }
  EXPECT_EQ(float_differs, 16);  // why the JSON line keeps the double mean
}

TEST(PoseCurl, ClampsEachJointAndCountsNoNumberAsStraight) {
  const Pose p = with_finger(2, 1.5f, -0.5f, std::nanf(""));
  EXPECT_EQ(joint_curl(p, 6), 1.0f);
  EXPECT_EQ(joint_curl(p, 7), 0.0f);
  EXPECT_EQ(joint_curl(p, 8), 0.0f);
  EXPECT_EQ(finger_curl(p, 2), 1.0f / 3.0f);
  EXPECT_EQ(finger_curl<double>(p, 2), 1.0 / 3.0);
}

}  // namespace
}  // namespace glovebridge::hal
