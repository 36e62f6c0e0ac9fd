// The 5DT USB report decoder and product id decoding, against hand-written bytes.
#include <gtest/gtest.h>

#include <vector>

#include "glovebridge/hal/inputs/fivedt_usb.hpp"
#include "glovebridge/sim/usb_reports.hpp"

namespace glovebridge::hal::inputs {

TEST(UsbReport, DecodesFingerWordsBigEndian) {
  std::vector<std::uint8_t> r(64, 0xEE);  // filler everywhere else must not leak in
  const std::uint8_t words[5][2] = {
      {0x01, 0x23}, {0x04, 0x56}, {0x07, 0x89}, {0x0A, 0xBC}, {0x0F, 0xFF}};
  const int offsets[5] = {0, 6, 12, 18, 24};  // words 0, 3, 6, 9, 12
  for (int f = 0; f < 5; ++f) {
    r[static_cast<std::size_t>(offsets[f])] = words[f][0];
    r[static_cast<std::size_t>(offsets[f] + 1)] = words[f][1];
  }
  RawFrame out;
  EXPECT_EQ(decode_usb_report(r, out), ReportStatus::ok);
  EXPECT_EQ(out.counts[0], 0x123);
  EXPECT_EQ(out.counts[1], 0x456);
  EXPECT_EQ(out.counts[2], 0x789);
  EXPECT_EQ(out.counts[3], 0xABC);
  EXPECT_EQ(out.counts[4], 0xFFF);
}

TEST(UsbReport, WrongLengthIsRefusedAndLeavesFrameAlone) {
  RawFrame out;
  out.counts = {1, 2, 3, 4, 5};
  for (std::size_t n : {0u, 1u, 32u, 63u, 65u, 128u}) {
    std::vector<std::uint8_t> r(n, 0x01);
    EXPECT_EQ(decode_usb_report(r, out), ReportStatus::bad_length) << n;
  }
  EXPECT_EQ(out.counts, (std::array<std::uint16_t, 5>{1, 2, 3, 4, 5}));
}

TEST(UsbReport, MoreThanTwelveBitsSaturates) {
  std::vector<std::uint8_t> r(64, 0);
  r[6] = 0x10;  // index word = 0x1000
  r[7] = 0x00;
  RawFrame out;
  EXPECT_EQ(decode_usb_report(r, out), ReportStatus::clamped);
  EXPECT_EQ(out.counts[1], 4095);
  EXPECT_EQ(out.counts[0], 0);
}

TEST(UsbReport, EmulatorEncoderRoundTrips) {
  const std::array<std::uint16_t, 5> c{0, 1, 2048, 4000, 4095};
  RawFrame out;
  ASSERT_EQ(decode_usb_report(glovebridge::sim::make_usb_report(c), out), ReportStatus::ok);
  EXPECT_EQ(out.counts, c);
}

TEST(UsbProductId, AllTwelveKnownIds) {
  struct Case {
    std::uint16_t pid;
    bool left;
    int sensors;
    UsbLink5dt link;
  };
  // VRPN's list of 5DT product ids.
  const Case cases[] = {
      {0x0000, false, 14, UsbLink5dt::wired},
      {0x0001, true, 14, UsbLink5dt::wired},
      {0x0002, false, 14, UsbLink5dt::wireless_port_a},
      {0x0003, true, 14, UsbLink5dt::wireless_port_a},
      {0x0006, false, 14, UsbLink5dt::wireless_port_b},
      {0x0007, true, 14, UsbLink5dt::wireless_port_b},
      {0x0010, false, 5, UsbLink5dt::wired},
      {0x0011, true, 5, UsbLink5dt::wired},
      {0x0012, false, 5, UsbLink5dt::wireless_port_a},
      {0x0013, true, 5, UsbLink5dt::wireless_port_a},
      {0x0016, false, 5, UsbLink5dt::wireless_port_b},
      {0x0017, true, 5, UsbLink5dt::wireless_port_b},
  };
  for (const auto& c : cases) {
    const UsbGloveId id = decode_product_id(c.pid);
    EXPECT_EQ(id.left_hand, c.left) << c.pid;
    EXPECT_EQ(id.sensors, c.sensors) << c.pid;
    EXPECT_EQ(id.link, c.link) << c.pid;
  }
  EXPECT_EQ(describe(decode_product_id(0x0010)), "right hand, 5 sensors, wired");
  EXPECT_EQ(describe(decode_product_id(0x0017)), "left hand, 5 sensors, wireless port B");
  EXPECT_EQ(decode_product_id(0x0004).link, UsbLink5dt::unknown);
  EXPECT_EQ(describe(decode_product_id(0x0004)), "right hand, 14 sensors, unknown link");
  EXPECT_EQ(describe(decode_product_id(0x0003)), "left hand, 14 sensors, wireless port A");
}

}  // namespace glovebridge::hal::inputs
