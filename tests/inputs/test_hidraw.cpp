// hidraw lookup in a sysfs-shaped tree, and the USB glove source reading the
// tree's FIFO "hidraw node" through the real open/poll/read path: frames, short
// reports, unplug, replug and the 2 s silence rule.
#include <gtest/gtest.h>

#include <memory>

#include "glovebridge/hal/inputs/hidraw_link.hpp"
#include "glovebridge/hal/inputs/hidraw_lookup.hpp"
#include "glovebridge/hal/inputs/libusb_link.hpp"
#include "glovebridge/hal/inputs/usb_glove_source.hpp"
#include "glovebridge/sim/usb_reports.hpp"
#include "temp_dir.hpp"

namespace glovebridge::hal::inputs {

using sim::FakeHidrawTree;
using sim::make_usb_report;
using testing::TempDir;

TEST(HidId, Parses) {
  auto id = parse_hid_id("0003:00005D70:00000010");
  ASSERT_TRUE(id);
  EXPECT_EQ(id->bus, 3u);
  EXPECT_EQ(id->vendor, 0x5D70);
  EXPECT_EQ(id->product, 0x0010);
  EXPECT_FALSE(parse_hid_id("0003:00005D70"));
  EXPECT_FALSE(parse_hid_id("0003:XYZ:00000010"));
  EXPECT_FALSE(parse_hid_id("0003:00015D70:00000010"));  // vendor above 16 bits
  EXPECT_FALSE(parse_hid_id(""));
}

TEST(HidrawLookup, FindsByVendorAndProductInFakeTree) {
  TempDir dir;
  FakeHidrawTree tree(dir.path());
  tree.plug("hidraw0", 0x046D, 0xC52B, "Logitech receiver");
  tree.plug("hidraw10", 0x5D70, 0x0011, "5DT left");
  tree.plug("hidraw9", 0x5D70, 0x0010, "5DT right");
  tree.add_uevent("hidraw3", "HID_ID=garbage\n");
  tree.add_uevent("hidraw4", "DRIVER=x\n");

  auto all = find_hidraw(tree.sysfs_root(), tree.dev_root(), 0x5D70, std::nullopt);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].name, "hidraw9");  // numeric order, not string order
  EXPECT_EQ(all[1].name, "hidraw10");
  EXPECT_EQ(all[0].dev_path, tree.dev_root() + "/hidraw9");
  EXPECT_EQ(all[0].hid_name, "5DT right");

  auto left = find_hidraw(tree.sysfs_root(), tree.dev_root(), 0x5D70, 0x0011);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].name, "hidraw10");
  EXPECT_TRUE(find_hidraw(tree.sysfs_root(), tree.dev_root(), 0x5D70, 0x0016).empty());
  EXPECT_TRUE(find_hidraw(dir / "nothing", tree.dev_root(), 0x5D70, std::nullopt).empty());
}

namespace {

struct Rig {
  TempDir dir;
  FakeHidrawTree tree{dir.path()};
  ManualClock clock;
  std::unique_ptr<UsbGloveSource> src;
  Rig() {
    HidrawLinkOptions o;
    o.product = 0x0010;
    o.sysfs_root = tree.sysfs_root();
    o.dev_root = tree.dev_root();
    UsbSourceOptions so;
    so.retry_ms = 100;
    src = std::make_unique<UsbGloveSource>(std::make_unique<HidrawLink>(o), so, &clock);
  }
};

}  // namespace

TEST(HidrawSource, WaitsForTheGloveThenDecodes) {
  Rig rig;
  RawFrame f;
  EXPECT_EQ(rig.src->read(f, 0), ReadResult::timeout);  // nothing plugged: not a loss
  // The vendor in hex, as lsusb and the board file write it (it said 23920).
  EXPECT_EQ(rig.src->last_error(),
            "no hidraw node with vendor 0x5d70 under " + rig.tree.sysfs_root() + "/class/hidraw");
  EXPECT_EQ(rig.src->stats().losses, 0u);

  rig.tree.plug("hidraw2", 0x5D70, 0x0010);
  rig.clock.advance_us(150000);  // past the retry interval
  rig.tree.send("hidraw2", make_usb_report({100, 200, 300, 400, 500}));
  ASSERT_EQ(rig.src->read(f, 100), ReadResult::frame);
  EXPECT_EQ(f.counts, (std::array<std::uint16_t, 5>{100, 200, 300, 400, 500}));
  EXPECT_EQ(f.t_us, rig.clock.now_us());
  EXPECT_NE(rig.src->describe().find("hidraw2"), std::string::npos);
}

TEST(HidrawSource, ShortAndLongReportsAreDroppedAndCounted) {
  Rig rig;
  rig.tree.plug("hidraw0", 0x5D70, 0x0010);
  RawFrame f;
  auto good = make_usb_report({1, 2, 3, 4, 5});
  // Built from a range rather than copy + pop_back: GCC 12 at -O3 reports a
  // false -Warray-bounds on the pop_back.
  const std::vector<std::uint8_t> shorter(good.begin(), good.end() - 1);
  auto longer = good;
  longer.push_back(0);
  rig.tree.send("hidraw0", shorter);
  EXPECT_EQ(rig.src->read(f, 50), ReadResult::timeout);
  rig.tree.send("hidraw0", longer);
  EXPECT_EQ(rig.src->read(f, 50), ReadResult::timeout);
  rig.tree.send("hidraw0", good);
  EXPECT_EQ(rig.src->read(f, 50), ReadResult::frame);
  EXPECT_EQ(rig.src->stats().malformed, 2u);
  EXPECT_EQ(rig.src->stats().frames, 1u);
}

TEST(HidrawSource, UnplugIsOneLossAndReplugReconnects) {
  Rig rig;
  rig.tree.plug("hidraw0", 0x5D70, 0x0010);
  RawFrame f;
  rig.tree.send("hidraw0", make_usb_report({7, 7, 7, 7, 7}));
  ASSERT_EQ(rig.src->read(f, 50), ReadResult::frame);

  rig.tree.unplug("hidraw0");
  EXPECT_EQ(rig.src->read(f, 50), ReadResult::lost);
  EXPECT_EQ(rig.src->stats().losses, 1u);
  // Still gone: waiting, not another loss.
  rig.clock.advance_us(200000);
  EXPECT_EQ(rig.src->read(f, 0), ReadResult::timeout);
  EXPECT_EQ(rig.src->stats().losses, 1u);

  // Back on another node, as after a real replug.
  rig.tree.plug("hidraw5", 0x5D70, 0x0010);
  rig.clock.advance_us(200000);
  rig.tree.send("hidraw5", make_usb_report({9, 8, 7, 6, 5}));
  ASSERT_EQ(rig.src->read(f, 50), ReadResult::frame);
  EXPECT_EQ(f.counts[0], 9);
  EXPECT_EQ(rig.src->stats().losses, 1u);
  EXPECT_EQ(rig.src->stats().frames, 2u);
}

TEST(HidrawSource, TwoSecondsOfSilenceIsALoss) {
  Rig rig;
  rig.tree.plug("hidraw0", 0x5D70, 0x0010);
  RawFrame f;
  rig.tree.send("hidraw0", make_usb_report({1, 1, 1, 1, 1}));
  ASSERT_EQ(rig.src->read(f, 10), ReadResult::frame);
  rig.clock.advance_us(1999000);
  EXPECT_EQ(rig.src->read(f, 0), ReadResult::timeout);
  rig.clock.advance_us(1000);
  EXPECT_EQ(rig.src->read(f, 0), ReadResult::lost);
  EXPECT_EQ(rig.src->stats().losses, 1u);
  // The node is still there, so the next attempt reconnects and reads again.
  rig.clock.advance_us(200000);
  rig.tree.send("hidraw0", make_usb_report({2, 2, 2, 2, 2}));
  ASSERT_EQ(rig.src->read(f, 50), ReadResult::frame);
  EXPECT_EQ(f.counts[0], 2);
}

TEST(HidrawSource, FixedDeviceThatIsMissing) {
  TempDir dir;
  HidrawLinkOptions o;
  o.device = dir / "hidraw7";
  UsbGloveSource src(std::make_unique<HidrawLink>(o));
  RawFrame f;
  EXPECT_EQ(src.read(f, 5), ReadResult::timeout);
  EXPECT_NE(src.last_error().find("hidraw7"), std::string::npos);
}

TEST(LibusbSource, NoGloveOnThisMachineIsATimeoutWithAReason) {
  // This machine has no 5DT glove on USB (the qemu stage has a gadget one):
  // the libusb backend must say so and keep waiting, not crash or block.
  LibusbLinkOptions o;
  o.product = 0x0010;
  UsbGloveSource src(std::make_unique<LibusbLink>(o));
  RawFrame f;
  EXPECT_EQ(src.read(f, 20), ReadResult::timeout);
  EXPECT_FALSE(src.last_error().empty());
  EXPECT_EQ(src.stats().losses, 0u);
  EXPECT_NE(src.describe().find("5d70:0010"), std::string::npos);
}

TEST(HidrawSource, NodeThatNeverReportsIsNotALoss) {
  Rig rig;
  rig.tree.plug("hidraw0", 0x5D70, 0x0010);
  RawFrame f;
  EXPECT_EQ(rig.src->read(f, 0), ReadResult::timeout);  // opens it
  rig.clock.advance_us(2100000);
  EXPECT_EQ(rig.src->read(f, 0), ReadResult::timeout);  // silent: closed, not lost
  EXPECT_EQ(rig.src->stats().losses, 0u);
  EXPECT_NE(rig.src->last_error().find("no report for 2000 ms"), std::string::npos);
  rig.clock.advance_us(200000);
  rig.tree.send("hidraw0", make_usb_report({3, 3, 3, 3, 3}));
  ASSERT_EQ(rig.src->read(f, 50), ReadResult::frame);  // reopened and reading
}

TEST(HidrawSource, TwoGlovesEachSourceFindsItsOwnHand) {
  // hand= on a source: the product id's bit 0 picks the glove, so a two-glove
  // board's sources never both open the first 5DT node; a left glove's words
  // are read little first when the board says so (left_order=little-first).
  TempDir dir;
  FakeHidrawTree tree(dir.path());
  ManualClock clock;
  tree.plug("hidraw1", 0x5D70, 0x0011, "5DT left");
  auto make = [&](glovebridge::core::Hand hand, bool little_first) {
    HidrawLinkOptions o;
    o.hand = hand;
    o.sysfs_root = tree.sysfs_root();
    o.dev_root = tree.dev_root();
    UsbSourceOptions so;
    so.retry_ms = 100;
    so.left_little_first = little_first;
    so.hand = hand;  // as the factory sets both from the board's hand=
    return std::make_unique<UsbGloveSource>(std::make_unique<HidrawLink>(o), so, &clock);
  };
  auto right = make(glovebridge::core::Hand::right, false);
  auto left = make(glovebridge::core::Hand::left, true);
  RawFrame f;
  EXPECT_EQ(right->read(f, 0), ReadResult::timeout) << "the right source took the left glove";
  EXPECT_NE(right->why_no_glove().find("no right-hand 5DT glove"), std::string::npos)
      << right->why_no_glove();
  tree.send("hidraw1", make_usb_report({500, 400, 300, 200, 100}));  // little first
  ASSERT_EQ(left->read(f, 100), ReadResult::frame);
  EXPECT_EQ(f.counts, (std::array<std::uint16_t, 5>{100, 200, 300, 400, 500}));
  EXPECT_EQ(left->notice(), "") << "the glove is the hand the source says";
  tree.plug("hidraw2", 0x5D70, 0x0010, "5DT right");
  clock.advance_us(150000);
  tree.send("hidraw2", make_usb_report({1, 2, 3, 4, 5}));
  ASSERT_EQ(right->read(f, 100), ReadResult::frame);
  EXPECT_EQ(f.counts, (std::array<std::uint16_t, 5>{1, 2, 3, 4, 5}));  // a right glove: as sent
  EXPECT_NE(right->describe().find("hidraw2"), std::string::npos);
}

TEST(HidrawSource, AGloveOfTheOtherHandIsSaidOnce) {
  // A one-glove board without hand=: its source is the right hand's; a left
  // glove is read, and the mismatch said (the bridge prints notice() once).
  TempDir dir;
  FakeHidrawTree tree(dir.path());
  ManualClock clock;
  tree.plug("hidraw1", 0x5D70, 0x0011, "5DT left");
  HidrawLinkOptions o;
  o.sysfs_root = tree.sysfs_root();
  o.dev_root = tree.dev_root();
  UsbGloveSource src(std::make_unique<HidrawLink>(o), UsbSourceOptions{}, &clock);
  tree.send("hidraw1", make_usb_report({1, 2, 3, 4, 5}));
  RawFrame f;
  ASSERT_EQ(src.read(f, 100), ReadResult::frame);
  EXPECT_EQ(src.notice(),
            "the glove is a left-hand one (product id 0x0011) but this source is the right "
            "hand's: its poses go out as the right hand's (say hand=left on the source line)");
}

}  // namespace glovebridge::hal::inputs
