// Every board file in boards/ loads, and every entry that belongs to the inputs
// is accepted by its factory; bad entries are refused naming file:line and why.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "glovebridge/hal/inputs/source_factory.hpp"
#include "glovebridge/hal/inputs/usb_glove_source.hpp"
#include "glovebridge/sim/usb_reports.hpp"
#include "temp_dir.hpp"

namespace glovebridge::hal::inputs {

using testing::TempDir;

namespace {
// Sources other parts build (the lead's simulator); an entry of theirs is not ours to refuse.
const std::set<std::string> kOtherSources = {"sim-synthetic", "sim-play"};

std::string refusal(const std::string& text) {
  try {
    Board b = parse_board(text, "bad.board");
    for (const auto& e : b.entries) check_input_entry(b, e);
  } catch (const BoardError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Boards, EveryBoardFileIsAccepted) {
  int boards = 0, ours = 0;
  for (const auto& f : std::filesystem::directory_iterator(GLOVEBRIDGE_BOARDS_DIR)) {
    if (f.path().extension() != ".board") continue;
    ++boards;
    SCOPED_TRACE(f.path().string());
    Board b = load_board(f.path().string());
    EXPECT_FALSE(b.description.empty());
    bool other = false;
    for (const BoardEntry* src : b.sources()) {  // one per hand
      if (kOtherSources.count(src->type)) {
        other = true;
        continue;
      }
      auto s = make_input_source(b, *src);
      ASSERT_TRUE(s) << src->where() << ": " << src->type << " not built";
      EXPECT_FALSE(s->describe().empty());
    }
    if (other) continue;
    for (const auto& e : b.entries) {
      if (e.keyword == "sink" || e.keyword == "set") continue;  // the outputs' and the bridge's
      EXPECT_TRUE(check_input_entry(b, e)) << e.where() << ": " << e.keyword << " " << e.type;
      ++ours;
    }
  }
  EXPECT_GE(boards, 4);
  EXPECT_GE(ours, 6);
}

TEST(Boards, TheNamedBoardsExist) {
  for (const char* n : {"rpi4", "rpi-zero2w", "beaglebone-black"}) {
    const std::string p = std::string(GLOVEBRIDGE_BOARDS_DIR) + "/" + n + ".board";
    EXPECT_EQ(load_board(p).name, n);
  }
}

TEST(Boards, UnknownTypeIsNotOurs) {
  Board b = parse_board("board x\nsource lidar\n", "x.board");
  EXPECT_EQ(make_input_source(b.source()), nullptr);
  EXPECT_FALSE(check_input_entry(b, b.entries[0]));
}

TEST(Boards, BadEntriesNameTheLineAndTheReason) {
  const std::string h = "board b\ndescription d\n";
  struct Case {
    std::string body, message;
  };
  const Case cases[] = {
      {"source 5dt-usb-hidraw produkt=0x10\n",
       "bad.board:3: source 5dt-usb-hidraw: unknown option produkt="},
      {"source 5dt-usb-hidraw product=0x10000\n",
       "bad.board:3: source 5dt-usb-hidraw: product=0x10000 is out of range 0..65535"},
      {"source 5dt-usb-libusb vendor=five\n",
       "bad.board:3: source 5dt-usb-libusb: vendor=five is not an integer"},
      {"source 5dt-usb-hidraw hand=right product=0x0011\n",
       "bad.board:3: source 5dt-usb-hidraw: product=0x0011 is a left-hand glove, not right"},
      {"source 5dt-usb-libusb left_order=sideways\n",
       "bad.board:3: source 5dt-usb-libusb: left_order=sideways is not little-first or "
       "thumb-first"},
      {"source 5dt-usb-hidraw silence_ms=0\n",
       "bad.board:3: source 5dt-usb-hidraw: silence_ms=0 is out of range 1..600000"},
      {"source 5dt-serial device=/dev/ttyUSB0\n", "bad.board:3: source 5dt-serial: missing model="},
      {"source 5dt-serial model=dg7 device=/dev/ttyUSB0\n",
       "bad.board:3: source 5dt-serial: model=dg7 is not one of dg5 dg5-wireless dg16 dg5-ultra"},
      {"source 5dt-serial model=dg5\n", "bad.board:3: source 5dt-serial: missing device="},
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 baud=12345\n",
       "bad.board:3: source 5dt-serial: baud=12345 is not a standard rate"},
      {"source 5dt-serial model=dg5-wireless device=/dev/ttyS0 mode=poll\n",
       "bad.board:3: source 5dt-serial: mode=poll needs a glove that takes commands (model=dg5)"},
      {"source 5dt-serial model=dg5-ultra device=/dev/ttyS0\n",
       "bad.board:3: source 5dt-serial: model=dg5-ultra: 5DT Data Glove 5 Ultra serial: layout NOT "
       "public and NOT "
       "verified; give header=/length=/fields= in the board"},
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 checksum=crc\n",
       "bad.board:3: source 5dt-serial: checksum=crc is not none, xor or sum"},
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 fields=1,2,3,4,9\n",
       "bad.board:3: source 5dt-serial: packet layout: a finger field lies outside the packet"},
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 fields=1,2,3\n",
       "bad.board:3: source 5dt-serial: fields= needs 5 byte offsets, thumb to little"},
      {"source iio-adc name=mcp3008\n",
       "bad.board:3: source iio-adc: no adc lines in the board and no channels= on the source "
       "line"},
      {"source iio-adc channels=0,1,2,3,4\n",
       "bad.board:3: source iio-adc: give exactly one of device= or name="},
      {"source iio-adc name=a bits=40 channels=0,1,2,3,4\n",
       "bad.board:3: source iio-adc: bits=40 is out of range 1..24"},
      // Issue 18: values that used to wrap, truncate or slip through a range check.
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 baud=4294977296\n",  // was read as 10000
       "bad.board:3: source 5dt-serial: baud=4294977296 is out of range 50..4000000"},
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 baud=99999999999999999999\n",
       "bad.board:3: source 5dt-serial: baud=99999999999999999999 is out of range 50..4000000"},
      // Lists and ranges go through the same integer getter (issue 16).
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 checksum_range=0-x\n",
       "bad.board:3: source 5dt-serial: checksum_range=0-x: 'x' is not an integer"},
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 checksum_range=0-99999999999999999999\n",
       "bad.board:3: source 5dt-serial: checksum_range=0-99999999999999999999: "
       "'99999999999999999999' is out of range 0..255"},
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 checksum_range=12\n",
       "bad.board:3: source 5dt-serial: checksum_range= is FROM-TO (bytes FROM..TO-1)"},
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 checksum_range=5-3\n",
       "bad.board:3: source 5dt-serial: checksum_range= FROM-TO needs 0 <= FROM < TO"},
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 header=0x55,0x1AA\n",
       "bad.board:3: source 5dt-serial: header=0x55,0x1AA: '0x1AA' is out of range 0..255"},
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 fields=1,2,,4,5\n",
       "bad.board:3: source 5dt-serial: fields=1,2,,4,5: '' is not an integer"},
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 width=4294967297\n",  // was read as 1
       "bad.board:3: source 5dt-serial: width=4294967297 is out of range 1..2"},
      {"source 5dt-serial model=dg5 device=/dev/ttyS0 length=-1\n",
       "bad.board:3: source 5dt-serial: length=-1 is out of range 1..255"},
      {"source iio-adc name=a rate_hz=1e-7 channels=0,1,2,3,4\n",
       "bad.board:3: source iio-adc: rate_hz=1e-7 is out of range 1..10000"},
      {"source iio-adc name=a rate_hz=nan channels=0,1,2,3,4\n",
       "bad.board:3: source iio-adc: rate_hz=nan is not a finite number"},
      {"source iio-adc name=a rate_hz=inf channels=0,1,2,3,4\n",
       "bad.board:3: source iio-adc: rate_hz=inf is not a finite number"},
      // One true/false spelling: yes or no.
      {"source 5dt-usb-replay file=x.reports realtime=1\n",
       "bad.board:3: source 5dt-usb-replay: realtime=1 is not yes or no"},
      {"source 5dt-usb-hidraw\ngpio button chip=gpiochip0 line=3 active_low=true\n",
       "bad.board:4: gpio button: active_low=true is not yes or no"},
      {"source 5dt-usb-hidraw\ngpio button chip=gpiochip0 line=3 debounce_ms=5000\n",
       "bad.board:4: gpio button: debounce_ms=5000 is out of range 0..1000"},
      {"source iio-adc name=a\nadc thumb channel=0\nadc index channel=1\nadc middle channel=2\nadc "
       "ring channel=3\n",
       "bad.board:3: source iio-adc: no 'adc little' line in the board"},
      {"source iio-adc name=a\nadc thumb channel=0\nadc index channel=1\nadc middle channel=2\nadc "
       "ring channel=3\n"
       "adc little channel=3\n",
       "bad.board:3: source iio-adc: ring and little share channel 3"},
      {"source iio-adc name=a\nadc thumb channel=0 open=100\nadc index channel=1\nadc middle "
       "channel=2\n"
       "adc ring channel=3\nadc little channel=4\n",
       "bad.board:4: adc thumb: give both open= and fist= or neither"},
      {"source iio-adc name=a\nadc thumb channel=0 gain=2\nadc index channel=1\nadc middle "
       "channel=2\n"
       "adc ring channel=3\nadc little channel=4\n",
       "bad.board:4: adc thumb: unknown option gain="},
      {"source 5dt-usb-hidraw\nadc thumb channel=0\n",
       "bad.board:4: adc thumb: adc lines need an iio-adc source"},
      {"source 5dt-usb-hidraw\ngpio button chip=gpiochip0\n",
       "bad.board:4: gpio button: missing line="},
      {"source 5dt-usb-replay file=does-not-exist.reports\n",
       "bad.board:3: source 5dt-usb-replay: does-not-exist.reports: cannot open report file"},
  };
  for (const auto& c : cases) EXPECT_EQ(refusal(h + c.body), c.message) << c.body;
}

TEST(Boards, SerialLayoutKeysBuildAVerifiedLayoutWithoutCode) {
  // What adding the Ultra's layout will look like once someone has verified it.
  Board b = parse_board(
      "board u\nsource 5dt-serial model=dg5-ultra device=/dev/ttyS0 header=0x55,0xAA length=13 "
      "width=2 bits=12 "
      "fields=2,4,6,8,10 checksum=xor checksum_at=12 checksum_range=0-12\n",
      "u.board");
  auto l = inputs::serial_layout_for(b.source());
  EXPECT_EQ(l.header, (std::vector<std::uint8_t>{0x55, 0xAA}));
  EXPECT_EQ(l.length, 13u);
  EXPECT_EQ(l.value_width, 2);
  EXPECT_EQ(l.checksum, inputs::Checksum::xor8);
  EXPECT_EQ(l.baud, 115200);
  EXPECT_TRUE(make_input_source(b.source()));
}

TEST(Boards, TheChecksumIsDetectedUnlessTheBoardFixesIt) {
  auto layout = [](const std::string& keys) {
    return inputs::serial_layout_for(
        parse_board("board d\nsource 5dt-serial model=dg5 device=/dev/ttyS0 " + keys + "\n",
                    "d.board")
            .source());
  };
  EXPECT_TRUE(layout("").detect_checksum);
  EXPECT_FALSE(layout("checksum=sum").detect_checksum);
  EXPECT_FALSE(layout("checksum=xor").detect_checksum);
  EXPECT_FALSE(layout("checksum_range=1-8").detect_checksum);
  EXPECT_FALSE(
      inputs::serial_layout_for(
          parse_board("board d\nsource 5dt-serial model=dg16 device=/dev/ttyS0\n", "d.board")
              .source())
          .detect_checksum);  // no checksum to detect
}

TEST(Boards, ReplayFileIsRelativeToTheBoard) {
  TempDir dir;
  std::filesystem::create_directories(dir / "boards/rec");
  glovebridge::sim::ReportGenOptions o;
  o.count = 3;
  glovebridge::sim::write_report_file(dir / "boards/rec/a.reports",
                                      glovebridge::sim::generate_reports(o));
  std::ofstream(dir / "boards/r.board")
      << "board r\nsource 5dt-usb-replay file=rec/a.reports realtime=no\n";
  auto s = make_input_source(load_board(dir / "boards/r.board"));
  ASSERT_TRUE(s);
  RawFrame f;
  EXPECT_EQ(s->read(f, 0), ReadResult::frame);
}

TEST(Boards, BridgeFastFlagIsAcceptedByLiveSources) {
  // The bridge adds realtime=no to any source under --fast.
  Board b = parse_board("board f\nsource 5dt-usb-hidraw product=0x10 realtime=no\n", "f.board");
  EXPECT_TRUE(make_input_source(b));
}

// The tools that read a glove without the bridge (glovectl capture and
// calibrate-live, the probe) refuse a simulated source with its line, in one
// wording.
TEST(Boards, AToolWithoutTheBridgeRefusesASimulatedSource) {
  const Board b = parse_board("board s\nsource sim-synthetic\nsink json\n", "s.board");
  try {
    require_input_source(b);
    FAIL() << "accepted";
  } catch (const BoardError& e) {
    EXPECT_STREQ(e.what(),
                 "s.board:2: source type 'sim-synthetic' is not a glove input (try the bridge for "
                 "simulated sources)");
  }
  EXPECT_TRUE(
      require_input_source(parse_board("board f\nsource 5dt-usb-hidraw realtime=no\n", "f.board")));
}

}  // namespace glovebridge::hal::inputs
