// The HID report descriptor, checked by parsing it item by item the way a host
// does (HID 1.11 section 6.2.2), and the report encoder/decoder.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "glovebridge/hal/outputs/finger_curl.hpp"
#include "glovebridge/hal/outputs/hid_report.hpp"
#include "test_poses.hpp"

namespace glovebridge::hal::outputs {
namespace {

// A small independent descriptor walker: the global state, and one record per
// Input main item.
struct InputField {
  std::uint32_t usage_page = 0;
  std::vector<std::uint32_t> usages;
  std::uint32_t usage_min = 0, usage_max = 0;
  std::int32_t logical_min = 0, logical_max = 0, physical_min = 0, physical_max = 0;
  std::uint32_t unit = 0;
  std::int32_t unit_exponent = 0;
  std::uint32_t report_size = 0, report_count = 0, report_id = 0;
  std::uint32_t application = 0;  // (page << 16) | usage of the enclosing collection
};

std::vector<InputField> walk(std::span<const std::uint8_t> d, int& depth_errors) {
  std::vector<InputField> out;
  InputField g;  // global + local state
  std::vector<std::uint32_t> locals;
  std::uint32_t umin = 0, umax = 0, application = 0, last_usage = 0;
  int depth = 0;
  depth_errors = 0;
  for (std::size_t i = 0; i < d.size();) {
    const std::uint8_t prefix = d[i];
    const int size = (prefix & 3) == 3 ? 4 : (prefix & 3);
    const int type = (prefix >> 2) & 3, tag = prefix >> 4;
    std::uint32_t u = 0;
    for (int k = 0; k < size; ++k) u |= static_cast<std::uint32_t>(d[i + 1 + k]) << (8 * k);
    std::int32_t s = static_cast<std::int32_t>(u);
    if (size == 1) s = static_cast<std::int8_t>(u);
    if (size == 2) s = static_cast<std::int16_t>(u);
    i += 1 + static_cast<std::size_t>(size);
    if (type == 1) {  // global
      switch (tag) {
        case 0:
          g.usage_page = u;
          break;
        case 1:
          g.logical_min = s;
          break;
        case 2:
          g.logical_max = s;
          break;
        case 3:
          g.physical_min = s;
          break;
        case 4:
          g.physical_max = s;
          break;
        case 5:
          g.unit_exponent =
              (u & 0x8) ? static_cast<std::int32_t>(u) - 16 : static_cast<std::int32_t>(u);
          break;
        case 6:
          g.unit = u;
          break;
        case 7:
          g.report_size = u;
          break;
        case 8:
          g.report_id = u;
          break;
        case 9:
          g.report_count = u;
          break;
        default:
          break;
      }
    } else if (type == 2) {  // local
      if (tag == 0) {
        locals.push_back(u);
        last_usage = u;
      }
      if (tag == 1) umin = u;
      if (tag == 2) umax = u;
    } else if (type == 0) {  // main
      if (tag == 0xA) {      // collection
        if (depth == 0) application = (g.usage_page << 16) | last_usage;
        ++depth;
      } else if (tag == 0xC) {
        if (--depth < 0) ++depth_errors;
      } else if (tag == 0x8) {  // input
        InputField f = g;
        f.usages = locals;
        f.usage_min = umin;
        f.usage_max = umax;
        f.application = application;
        out.push_back(f);
      }
      locals.clear();
      umin = umax = 0;
    }
  }
  if (depth != 0) ++depth_errors;
  return out;
}

TEST(HidDescriptor, ReportSizesMatchTheEncoder) {
  int errors = 0;
  const auto fields = walk(hid::report_descriptor(), errors);
  EXPECT_EQ(errors, 0) << "unbalanced collections";
  std::map<std::uint32_t, std::uint32_t> bits;
  for (const auto& f : fields) bits[f.report_id] += f.report_size * f.report_count;
  ASSERT_EQ(bits.size(), 2u);
  EXPECT_EQ(bits[hid::kPoseReportId] / 8 + 1, hid::kPoseReportSize);
  EXPECT_EQ(bits[hid::kCurlReportId] / 8 + 1, hid::kCurlReportSize);
  EXPECT_EQ(bits[hid::kPoseReportId] % 8, 0u);
}

TEST(HidDescriptor, TwoGlovesHaveTheirOwnReportIds) {
  // Right 1 and 2, left 3 and 4: the same layouts, so each hand's reports have
  // the encoder's sizes; the one-glove descriptor is the two-glove one's start.
  for (const auto hands : {hid::kLeftHand, hid::kBothHands}) {
    int errors = 0;
    const auto fields = walk(hid::report_descriptor(hands), errors);
    EXPECT_EQ(errors, 0);
    std::map<std::uint32_t, std::uint32_t> bits;
    for (const auto& f : fields) bits[f.report_id] += f.report_size * f.report_count;
    ASSERT_EQ(bits.size(), hands == hid::kBothHands ? 4u : 2u);
    for (const auto hand : {core::Hand::right, core::Hand::left}) {
      if ((hands & core::hand_bit(hand)) == 0) continue;
      EXPECT_EQ(bits[hid::pose_report_id(hand)] / 8 + 1, hid::kPoseReportSize);
      EXPECT_EQ(bits[hid::curl_report_id(hand)] / 8 + 1, hid::kCurlReportSize);
      EXPECT_EQ(hid::report_size(hid::pose_report_id(hand)), hid::kPoseReportSize);
      EXPECT_EQ(hid::report_size(hid::curl_report_id(hand)), hid::kCurlReportSize);
    }
  }
  EXPECT_EQ(hid::pose_report_id(core::Hand::left), 3);
  EXPECT_EQ(hid::curl_report_id(core::Hand::left), 4);
  const auto one = hid::report_descriptor(), both = hid::report_descriptor(hid::kBothHands);
  ASSERT_EQ(both.size(), 2 * one.size());
  EXPECT_TRUE(std::equal(one.begin(), one.end(), both.begin()));
  EXPECT_FALSE(hid::compare_descriptor(both, hid::kBothHands).has_value());
  EXPECT_TRUE(hid::compare_descriptor(one, hid::kBothHands).has_value());
  EXPECT_EQ(hid::report_size(5), 0u);
}

TEST(HidReport, ALeftPoseGoesInTheLeftHandsReports) {
  Pose p = testing::make_pose(7);
  p.hand = core::Hand::left;
  const auto pose = hid::encode_pose_report(p);
  const auto curl = hid::encode_curl_report(p);
  EXPECT_EQ(pose[0], 3);
  EXPECT_EQ(curl[0], 4);
  const auto d = hid::decode_report(pose);
  ASSERT_TRUE(std::holds_alternative<hid::DecodedPose>(d));
  EXPECT_EQ(std::get<hid::DecodedPose>(d).hand, core::Hand::left);
  EXPECT_EQ(std::get<hid::DecodedPose>(d).seq, 7);
  const auto c = hid::decode_report(curl);
  ASSERT_TRUE(std::holds_alternative<hid::DecodedCurl>(c));
  EXPECT_EQ(std::get<hid::DecodedCurl>(c).hand, core::Hand::left);
  // The same bytes after the id as the right hand's reports.
  p.hand = core::Hand::right;
  const auto right = hid::encode_pose_report(p);
  EXPECT_TRUE(std::equal(right.begin() + 1, right.end(), pose.begin() + 1));
  const auto rd = hid::decode_report(right);
  EXPECT_EQ(std::get<hid::DecodedPose>(rd).hand, core::Hand::right);
}

TEST(HidDescriptor, AnglesAreCentidegreesOnTheVendorPage) {
  int errors = 0;
  const auto fields = walk(hid::report_descriptor(), errors);
  ASSERT_GE(fields.size(), 1u);
  const auto& a = fields[0];
  EXPECT_EQ(a.usage_page, 0xFF00u);
  EXPECT_EQ(a.application, 0xFF000001u);
  EXPECT_EQ(a.report_id, hid::kPoseReportId);
  EXPECT_EQ(a.report_count, 15u);
  EXPECT_EQ(a.report_size, 16u);
  EXPECT_EQ(a.usage_max - a.usage_min + 1, 15u);
  EXPECT_EQ(a.unit, 0x14u);  // English Rotation, degrees
  EXPECT_EQ(a.unit_exponent, -2);
  EXPECT_EQ(a.logical_min, -18000);
  EXPECT_EQ(a.logical_max, 18000);
  EXPECT_EQ(a.physical_min, -18000);
  EXPECT_EQ(a.physical_max, 18000);
  // Nothing after the angles carries their unit by accident.
  for (std::size_t i = 1; i < fields.size(); ++i) EXPECT_EQ(fields[i].unit, 0u) << "field " << i;
}

TEST(HidDescriptor, JoystickHasAtMostEightGenericDesktopAxes) {
  int errors = 0;
  const auto fields = walk(hid::report_descriptor(), errors);
  int axes = 0, buttons = 0, padding_bits = 0;
  for (const auto& f : fields) {
    if (f.application != 0x00010004u) continue;  // Generic Desktop / Joystick
    EXPECT_EQ(f.report_id, hid::kCurlReportId);
    if (f.usage_page == 0x09u && f.usage_min == 1) {  // Button page: the gestures
      EXPECT_EQ(f.usage_max, 13u);
      EXPECT_EQ(f.report_count, 13u);
      EXPECT_EQ(f.report_size, 1u);
      EXPECT_EQ(f.logical_min, 0);
      EXPECT_EQ(f.logical_max, 1);
      buttons += static_cast<int>(f.report_count);
      continue;
    }
    if (f.usages.empty() && f.usage_min == 0) {  // constant padding
      padding_bits += static_cast<int>(f.report_size * f.report_count);
      continue;
    }
    EXPECT_EQ(f.usage_page, 0x01u);
    EXPECT_EQ(f.logical_min, 0);
    EXPECT_EQ(f.logical_max, 4095);
    axes += static_cast<int>(f.report_count);
    EXPECT_EQ(f.usages.size(), f.report_count);  // one distinct usage per axis
  }
  EXPECT_EQ(axes, 5);
  EXPECT_LE(axes, 8);
  EXPECT_EQ(buttons, 13);
  EXPECT_EQ((buttons + padding_bits) % 8, 0);
}

TEST(HidReport, PoseRoundTripsWithinACentidegree) {
  for (std::uint32_t n = 0; n < 200; ++n) {
    const Pose p = testing::make_pose(n, 1 + static_cast<int>(n % 8));
    const auto r = hid::encode_pose_report(p);
    const auto d = hid::decode_report(r);
    ASSERT_TRUE(std::holds_alternative<hid::DecodedPose>(d));
    const auto& q = std::get<hid::DecodedPose>(d);
    EXPECT_EQ(q.seq, p.seq & 0xffff);
    EXPECT_EQ(q.status, p.status);
    EXPECT_EQ(q.motion_count, p.motion_count);
    for (int j = 0; j < kJoints; ++j) {
      EXPECT_NEAR(q.angle_deg[j], p.angle_deg[j], 0.005f + 1e-4f) << "joint " << j;
    }
    for (int m = 0; m < p.motion_count; ++m) EXPECT_NEAR(q.ratio[m], p.ratio[m], 0.00005f + 1e-6f);
  }
}

TEST(HidReport, BytesAreLittleEndianAtTheDocumentedOffsets) {
  Pose p;
  p.seq = 0x12345;
  p.angle_deg[0] = 1.0f;    // 100 = 0x0064
  p.angle_deg[14] = -2.5f;  // -250 = 0xFF06
  p.motion_count = 2;
  p.ratio = {0.25f, 0.75f};
  p.status = kStatusSourceOk;
  const auto r = hid::encode_pose_report(p);
  EXPECT_EQ(r[0], 1);
  EXPECT_EQ(r[1], 0x64);
  EXPECT_EQ(r[2], 0x00);
  EXPECT_EQ(r[29], 0x06);
  EXPECT_EQ(r[30], 0xFF);
  EXPECT_EQ(r[31], 0xC4);  // 2500
  EXPECT_EQ(r[32], 0x09);
  EXPECT_EQ(r[33], 0x4C);  // 7500 = 0x1D4C
  EXPECT_EQ(r[34], 0x1D);
  EXPECT_EQ(r[47], 2);
  EXPECT_EQ(r[48], kStatusSourceOk);
  EXPECT_EQ(r[49], 0x45);  // seq low 16 bits: 0x2345
  EXPECT_EQ(r[50], 0x23);
}

TEST(HidReport, SaturationIsFlaggedInTheStatus) {
  Pose p;
  p.angle_deg[3] = 500.0f;
  p.angle_deg[4] = std::nanf("");
  const auto d = std::get<hid::DecodedPose>(hid::decode_report(hid::encode_pose_report(p)));
  EXPECT_FLOAT_EQ(d.angle_deg[3], 180.0f);
  EXPECT_FLOAT_EQ(d.angle_deg[4], 0.0f);
  EXPECT_TRUE(d.status & kStatusClamped);
  EXPECT_FALSE(
      std::get<hid::DecodedPose>(hid::decode_report(hid::encode_pose_report(Pose{}))).status &
      kStatusClamped);
}

TEST(HidReport, CurlReportCarriesTheSharedCurl) {
  const Pose p = testing::make_pose(7);
  const auto d = std::get<hid::DecodedCurl>(hid::decode_report(hid::encode_curl_report(p)));
  for (int f = 0; f < kFingers; ++f) EXPECT_EQ(d.curl[f], curl_to_int(finger_curl(p, f)));
}

TEST(HidReport, CurlReportCarriesTheGesturesAsButtons) {
  Pose p = testing::make_pose(3);
  p.buttons = kButtonGrab | kButtonTrigger;
  p.fingers_closed = 0b00011;  // thumb, index closed
  p.fingers_open = 0b11100;    // middle, ring, little open
  const auto r = hid::encode_curl_report(p);
  // bits 0-2 grab pinch trigger, 3-7 closed thumb..little, 8-12 open thumb..little
  EXPECT_EQ(r[hid::kCurlButtonsAt] | r[hid::kCurlButtonsAt + 1] << 8,
            0b1 | 0b100 | 0b00011 << 3 | 0b11100 << 8);
  const auto d = std::get<hid::DecodedCurl>(hid::decode_report(r));
  EXPECT_EQ(hid::five_dt_number(d.buttons), 0b1110) << "index closed, the rest open";
  p.fingers_open = 0b10100;  // ring neither open nor closed: in between
  EXPECT_EQ(hid::five_dt_number(
                std::get<hid::DecodedCurl>(hid::decode_report(hid::encode_curl_report(p))).buttons),
            -1);
  auto bad = r;
  bad[hid::kCurlButtonsAt + 1] = 0x80;  // a padding bit set
  EXPECT_EQ(std::get<hid::DecodeError>(hid::decode_report(bad)).offset, hid::kCurlButtonsAt + 1);
}

TEST(HidReport, BadReportsNameTheOffset) {
  auto r = hid::encode_pose_report(testing::make_pose(1));
  auto err = [](const hid::Decoded& d) { return std::get<hid::DecodeError>(d); };
  EXPECT_EQ(err(hid::decode_report(std::span(r).first(10))).offset, 10u);
  r[5] = 0x80;  // angle 2 = 0x7F80 = 32640 centidegrees, out of range
  r[6] = 0x7F;
  EXPECT_EQ(err(hid::decode_report(r)).offset, 5u);
  std::uint8_t unknown[] = {9, 0, 0};
  EXPECT_EQ(err(hid::decode_report(unknown)).offset, 0u);
  EXPECT_NE(err(hid::decode_report(unknown)).what.find("unknown report id 9"), std::string::npos);
}

}  // namespace
}  // namespace glovebridge::hal::outputs
