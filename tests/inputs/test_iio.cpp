// The IIO ADC source against a sysfs-shaped folder: lookup by name and number,
// resolution scaling, the open/fist range, bad values, unbind and rebind.
#include <gtest/gtest.h>

#include "glovebridge/hal/inputs/iio_adc_source.hpp"
#include "glovebridge/sim/iio_tree.hpp"
#include "temp_dir.hpp"

namespace glovebridge::hal::inputs {

using sim::FakeIioDevice;
using testing::TempDir;

namespace {
IioAdcOptions base(const TempDir& dir) {
  IioAdcOptions o;
  o.sysfs_root = dir / "sys";
  o.rate_hz = 1000;
  o.retry_ms = 10;
  return o;
}
}  // namespace

TEST(SysfsInt, Parses) {
  long v = 0;
  EXPECT_TRUE(parse_sysfs_int("512\n", 4, v));
  EXPECT_EQ(v, 512);
  EXPECT_TRUE(parse_sysfs_int("     -3\n", 8, v));
  EXPECT_EQ(v, -3);
  EXPECT_FALSE(parse_sysfs_int("", 0, v));
  EXPECT_FALSE(parse_sysfs_int("12a\n", 4, v));
  EXPECT_FALSE(parse_sysfs_int("\n", 1, v));
}

TEST(IioSource, FindsDeviceByNameAndScalesTenBits) {
  TempDir dir;
  FakeIioDevice other(dir / "sys", 0, "ina219", 2);
  FakeIioDevice adc(dir / "sys", 1, "mcp3008", 8);
  auto o = base(dir);
  o.name = "mcp3008";
  o.bits = 10;
  o.channel = {7, 0, 1, 2, 3};  // thumb on channel 7
  const long v[8] = {0, 1, 512, 1022, 5, 5, 5, 1023};
  for (int k = 0; k < 8; ++k) adc.set(k, v[k]);
  IioAdcSource src(o);
  RawFrame f;
  ASSERT_EQ(src.read(f, 100), ReadResult::frame) << src.last_error();
  EXPECT_EQ(f.counts, (std::array<std::uint16_t, 5>{4095, 0, 4, 2050, 4091}));
  EXPECT_NEAR(src.volts_per_count()[0], 0.000805664, 1e-9);
  EXPECT_NE(src.describe().find("iio:device1"), std::string::npos);

  adc.set(7, 0);  // the next read sees the new value through the same open fd
  ASSERT_EQ(src.read(f, 100), ReadResult::frame);
  EXPECT_EQ(f.counts[0], 0);
}

TEST(IioSource, SixteenBitAdcAndNegativeReadings) {
  TempDir dir;
  FakeIioDevice adc(dir / "sys", 0, "ads1115", 4);
  auto o = base(dir);
  o.device = "iio:device0";
  o.bits = 16;
  o.channel = {0, 1, 2, 3, 0};
  adc.set(0, 65535);
  adc.set(1, -20);  // a differential input below zero clamps to 0
  adc.set(2, 32768);
  adc.set(3, 16);
  IioAdcSource src(o);
  RawFrame f;
  ASSERT_EQ(src.read(f, 100), ReadResult::frame);
  EXPECT_EQ(f.counts, (std::array<std::uint16_t, 5>{4095, 0, 2048, 1, 4095}));
}

TEST(IioSource, OpenFistRangeMapsToFullScaleEitherDirection) {
  TempDir dir;
  FakeIioDevice adc(dir / "sys", 0, "adc", 5);
  auto o = base(dir);
  o.device = "iio:device0";
  FlexRange r;
  r.open = {1000, 3000, 1000, 1000, 1000};
  r.fist = {3000, 1000, 3000, 3000, 3000};  // index reads lower when bent
  o.range = r;
  adc.set(0, 2000);
  adc.set(1, 2000);
  adc.set(2, 500);
  adc.set(3, 3500);
  adc.set(4, 1000);
  IioAdcSource src(o);
  RawFrame f;
  ASSERT_EQ(src.read(f, 100), ReadResult::frame);
  EXPECT_EQ(f.counts, (std::array<std::uint16_t, 5>{2048, 2048, 0, 4095, 0}));
}

TEST(IioSource, RangeThatDoesNotMoveIsRefused) {
  TempDir dir;
  auto o = base(dir);
  o.device = "iio:device0";
  FlexRange r;
  r.open = {1000, 1000, 1000, 1000, 1000};
  r.fist = {3000, 3000, 1005, 3000, 3000};
  o.range = r;
  try {
    IioAdcSource src(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("middle"), std::string::npos);
  }
}

TEST(IioSource, GarbageValueIsCountedAndSkipped) {
  TempDir dir;
  FakeIioDevice adc(dir / "sys", 0, "adc", 5);
  auto o = base(dir);
  o.device = "iio:device0";
  IioAdcSource src(o);
  RawFrame f;
  ASSERT_EQ(src.read(f, 100), ReadResult::frame);
  adc.set_text(2, "oops\n");
  EXPECT_EQ(src.read(f, 100), ReadResult::timeout);
  EXPECT_EQ(src.stats().malformed, 1u);
  adc.set(2, 7);
  ASSERT_EQ(src.read(f, 100), ReadResult::frame);
  EXPECT_EQ(f.counts[2], 7);
}

TEST(IioSource, UnbindIsLostAndRebindRecovers) {
  TempDir dir;
  auto o = base(dir);
  o.name = "mcp3008";
  o.bits = 10;
  RawFrame f;
  auto adc = std::make_unique<FakeIioDevice>(dir / "sys", 0, "mcp3008", 5);
  IioAdcSource src(o);
  ASSERT_EQ(src.read(f, 100), ReadResult::frame);
  adc->remove();
  adc.reset();
  EXPECT_EQ(src.read(f, 100), ReadResult::lost);
  EXPECT_EQ(src.read(f, 20), ReadResult::timeout);
  EXPECT_EQ(src.stats().losses, 1u);
  // Rebound as another device number: found again by name.
  FakeIioDevice again(dir / "sys", 3, "mcp3008", 5);
  again.set(0, 1023);
  ReadResult r = ReadResult::timeout;
  // Bounded by a count of reads (each retries the scan), generous for a busy machine.
  for (int i = 0; i < 500 && r != ReadResult::frame; ++i) r = src.read(f, 20);
  ASSERT_EQ(r, ReadResult::frame);
  EXPECT_EQ(f.counts[0], 4095);
  EXPECT_EQ(src.stats().losses, 1u);
}

TEST(IioSource, MissingChannelFileNamesIt) {
  TempDir dir;
  FakeIioDevice adc(dir / "sys", 0, "adc", 3);
  auto o = base(dir);
  o.device = "iio:device0";  // channels 3 and 4 do not exist
  IioAdcSource src(o);
  RawFrame f;
  EXPECT_EQ(src.read(f, 5), ReadResult::timeout);
  EXPECT_NE(src.last_error().find("in_voltage3_raw"), std::string::npos);
}

}  // namespace glovebridge::hal::inputs
