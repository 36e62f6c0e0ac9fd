#include "glovebridge/hal/inputs/source_factory.hpp"

#include <filesystem>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/inputs/fivedt_usb.hpp"
#include "glovebridge/hal/inputs/hidraw_link.hpp"
#include "glovebridge/hal/inputs/libusb_link.hpp"
#include "glovebridge/hal/inputs/serial_glove_source.hpp"
#include "glovebridge/hal/inputs/serial_port.hpp"
#include "glovebridge/hal/inputs/usb_glove_source.hpp"
#include "glovebridge/hal/inputs/usb_replay_source.hpp"
#include "glovebridge/hal/serial_speed.hpp"

namespace glovebridge::hal::inputs {

namespace {

std::optional<std::uint16_t> usb_id(const BoardEntry& e, const std::string& key) {
  if (!e.get(key)) return std::nullopt;
  return static_cast<std::uint16_t>(e.get_int(key, 0, 0, 0xFFFF));
}

int positive_ms(const BoardEntry& e, const std::string& key, int fallback) {
  return static_cast<int>(e.get_int(key, fallback, 1, 600000));
}

// A path in a board file is relative to the board file's folder.
std::string board_path(const BoardEntry& e, const std::string& p) {
  namespace fs = std::filesystem;
  if (p.empty() || fs::path(p).is_absolute() || e.file.empty()) return p;
  return (fs::path(e.file).parent_path() / p).lexically_normal().string();
}

// The board's hand= (not said: nullopt).
std::optional<core::Hand> said_hand(const BoardEntry& e) {
  if (!e.get("hand")) return std::nullopt;
  return source_hand(e);
}

// left_order=little-first|thumb-first: how a left glove's fingers come.
bool left_little_first(const BoardEntry& e, bool fallback) {
  const auto v = e.get("left_order");
  if (!v) return fallback;
  if (*v == "little-first") return true;
  if (*v == "thumb-first") return false;
  e.refuse("left_order=" + *v + " is not little-first or thumb-first");
}

const std::vector<std::string> kSerialLayoutKeys = {
    "header", "length", "fields", "width", "bits", "checksum", "checksum_at", "checksum_range"};

std::unique_ptr<GloveSource> make_usb(const BoardEntry& e, bool hidraw) {
  UsbSourceOptions so;
  so.silence_ms = positive_ms(e, "silence_ms", so.silence_ms);
  so.retry_ms = positive_ms(e, "retry_ms", so.retry_ms);
  so.left_little_first = left_little_first(e, false);
  so.hand = source_hand(e);
  // hand=: only that hand's gloves (the product id's bit 0), so the two sources
  // of a two-glove board each find their own; a product= of the other hand is
  // a contradiction.
  const auto hand = said_hand(e);
  const auto product = usb_id(e, "product");
  if (hand && product && product_hand(*product) != *hand)
    e.refuse("product=" + e.require("product") + " is a " +
             core::hand_name(product_hand(*product)) + "-hand glove, not " +
             core::hand_name(*hand));
  if (hidraw) {
    HidrawLinkOptions o;
    o.vendor = usb_id(e, "vendor").value_or(o.vendor);
    o.product = product;
    o.hand = hand;
    o.device = board_path(e, e.get_or("device", ""));
    o.sysfs_root = board_path(e, e.get_or("sysfs", o.sysfs_root));
    o.dev_root = board_path(e, e.get_or("dev", o.dev_root));
    return std::make_unique<UsbGloveSource>(std::make_unique<HidrawLink>(o), so);
  }
  LibusbLinkOptions o;
  o.vendor = usb_id(e, "vendor").value_or(o.vendor);
  o.product = product;
  o.hand = hand;
  return std::make_unique<UsbGloveSource>(std::make_unique<LibusbLink>(o), so);
}

std::unique_ptr<GloveSource> make_replay(const BoardEntry& e) {
  ReplayOptions o;
  o.realtime = e.get_bool("realtime", true);
  o.loop = e.get_bool("loop", false);
  o.silence_ms = positive_ms(e, "silence_ms", o.silence_ms);
  const std::string file = board_path(e, e.require("file"));
  std::vector<RecordedReport> reports;
  try {
    reports = read_report_file(file);
  } catch (const std::exception& ex) {
    e.refuse(ex.what());
  }
  return std::make_unique<UsbReplaySource>(std::move(reports), file, o);
}

std::vector<std::string> serial_keys() {
  std::vector<std::string> keys = {"model",      "device",   "baud",     "mode",
                                   "silence_ms", "retry_ms", "realtime", "left_order"};
  keys.insert(keys.end(), kSerialLayoutKeys.begin(), kSerialLayoutKeys.end());
  return keys;
}

// iio_options_for() checks them too: it also reads a source line for the adc lines.
const std::vector<std::string> kIioKeys = {"device",  "name",     "sysfs",    "bits",
                                           "rate_hz", "channels", "retry_ms", "realtime"};

std::unique_ptr<GloveSource> make_serial(const BoardEntry& e) {
  PacketLayout layout = serial_layout_for(e);
  SerialSourceOptions o;
  o.device = board_path(e, e.require("device"));
  // The range keeps the value an int; is_standard_baud() then keeps the standard rates.
  o.baud = static_cast<int>(e.get_int("baud", layout.baud, 50, 4'000'000));
  if (!is_standard_baud(o.baud))
    e.refuse("baud=" + std::to_string(o.baud) + " is not a standard rate");
  const std::string mode = e.get_or("mode", "stream");
  if (mode != "stream" && mode != "poll") e.refuse("mode=" + mode + " is not stream or poll");
  if (mode == "poll" && !layout.command_protocol)
    e.refuse("mode=poll needs a glove that takes commands (model=dg5)");
  o.poll_mode = mode == "poll";
  o.hand = said_hand(e);
  o.silence_ms = positive_ms(e, "silence_ms", o.silence_ms);
  o.retry_ms = positive_ms(e, "retry_ms", o.retry_ms);
  return std::make_unique<SerialGloveSource>(layout, o);
}

std::unique_ptr<GloveSource> make_iio(const Board* board, const BoardEntry& e) {
  IioAdcOptions o = iio_options_for(board, e);
  try {
    return std::make_unique<IioAdcSource>(o);
  } catch (const std::invalid_argument& ex) {
    e.refuse(ex.what());
  }
}

}  // namespace

PacketLayout serial_layout_for(const BoardEntry& e) {
  const std::string model = e.require("model");
  const PacketLayout* row = find_layout(model);
  if (!row) {
    std::string known;
    for (const auto& l : builtin_layouts()) known += " " + l.model;
    e.refuse("model=" + model + " is not one of" + known);
  }
  PacketLayout l = *row;
  if (auto h = e.get("header")) {
    l.header.clear();
    for (long v : e.get_int_list("header", 0, 255))
      l.header.push_back(static_cast<std::uint8_t>(v));
  }
  l.length = static_cast<std::size_t>(e.get_int("length", static_cast<long>(l.length), 1, 255));
  l.value_width = static_cast<int>(e.get_int("width", l.value_width, 1, 2));
  l.value_bits = static_cast<int>(e.get_int("bits", l.value_bits, 1, 16));
  if (e.get("fields")) {
    auto f = e.get_int_list("fields", 0, 254);
    if (f.size() != kFingers) e.refuse("fields= needs 5 byte offsets, thumb to little");
    for (std::size_t i = 0; i < f.size(); ++i) l.finger_offset[i] = static_cast<std::size_t>(f[i]);
  }
  // A board that names the checksum or its bytes fixes it; else the framer
  // detects the variant from the first packets (docs/INPUTS.md).
  if (e.get("checksum") || e.get("checksum_range")) l.detect_checksum = false;
  if (auto c = e.get("checksum")) {
    if (*c == "none")
      l.checksum = Checksum::none;
    else if (*c == "xor")
      l.checksum = Checksum::xor8;
    else if (*c == "sum")
      l.checksum = Checksum::sum8;
    else
      e.refuse("checksum=" + *c + " is not none, xor or sum");
  }
  l.checksum_at =
      static_cast<std::size_t>(e.get_int("checksum_at", static_cast<long>(l.checksum_at), 0, 254));
  l.left_little_first = left_little_first(e, l.left_little_first);
  if (e.get("checksum_range")) {
    // Bytes FROM..TO-1 of a packet of at most 255 bytes.
    const auto r = e.get_int_list("checksum_range", 0, 255, '-');
    if (r.size() != 2) e.refuse("checksum_range= is FROM-TO (bytes FROM..TO-1)");
    if (r[1] <= r[0]) e.refuse("checksum_range= FROM-TO needs 0 <= FROM < TO");
    l.checksum_from = static_cast<std::size_t>(r[0]);
    l.checksum_to = static_cast<std::size_t>(r[1]);
  }
  if (!l.complete()) e.refuse("model=" + model + ": " + l.note);
  if (auto why = validate_layout(l); !why.empty()) e.refuse("packet layout: " + why);
  return l;
}

IioAdcOptions iio_options_for(const Board* board, const BoardEntry& e) {
  e.check_keys(kIioKeys);
  IioAdcOptions o;
  // "iio:device0" is a name under the sysfs root; a path is relative to the board.
  o.device = e.get_or("device", "");
  if (o.device.find('/') != std::string::npos) o.device = board_path(e, o.device);
  o.name = e.get_or("name", "");
  if (o.device.empty() == o.name.empty()) e.refuse("give exactly one of device= or name=");
  o.sysfs_root = board_path(e, e.get_or("sysfs", o.sysfs_root));
  o.bits = static_cast<int>(e.get_int("bits", 12, 1, 24));
  o.rate_hz = e.get_double("rate_hz", 100.0, 1.0, 10000.0);
  o.retry_ms = positive_ms(e, "retry_ms", o.retry_ms);

  const bool from_board = board && !board->all("adc").empty();
  if (from_board && e.get("channels")) e.refuse("channels= and adc lines both given; use one");
  if (!from_board) {
    if (!e.get("channels"))
      e.refuse("no adc lines in the board and no channels= on the source line");
    auto c = e.get_int_list("channels", 0, 255);
    if (c.size() != kFingers) e.refuse("channels= needs 5 channel numbers, thumb to little");
    for (std::size_t i = 0; i < c.size(); ++i) o.channel[i] = static_cast<int>(c[i]);
    return o;
  }
  const auto& names = core::kFingerNames;
  FlexRange range;
  int with_range = 0;
  for (int f = 0; f < kFingers; ++f) {
    const auto i = static_cast<std::size_t>(f);
    const BoardEntry* a = board->find("adc", names[f]);
    if (!a) e.refuse(std::string("no 'adc ") + names[f] + "' line in the board");
    a->check_keys({"channel", "open", "fist"});
    a->require("channel");
    o.channel[i] = static_cast<int>(a->get_int("channel", 0, 0, 255));
    const bool has_open = a->get("open").has_value(), has_fist = a->get("fist").has_value();
    if (has_open != has_fist) a->refuse("give both open= and fist= or neither");
    if (has_open) {
      // 12-bit counts.
      range.open[i] = static_cast<std::uint16_t>(a->get_int("open", 0, 0, kMaxCount));
      range.fist[i] = static_cast<std::uint16_t>(a->get_int("fist", 0, 0, kMaxCount));
      ++with_range;
    }
  }
  for (std::size_t i = 0; i < kFingers; ++i)
    for (std::size_t j = i + 1; j < kFingers; ++j)
      if (o.channel[i] == o.channel[j])
        e.refuse(std::string(names[i]) + " and " + names[j] + " share channel " +
                 std::to_string(o.channel[i]));
  if (with_range != 0 && with_range != kFingers)
    e.refuse("open=/fist= given for some fingers only");
  if (with_range == kFingers) {
    if (auto why = validate(range); !why.empty()) e.refuse(why);
    o.range = range;
  }
  return o;
}

const PartTypes<GloveSource>& source_types() {
  static const PartTypes<GloveSource> types = {
      {"source",
       "5dt-usb-hidraw",
       {"vendor", "product", "device", "sysfs", "dev", "silence_ms", "retry_ms", "realtime",
        "left_order"},
       [](const BoardEntry& e, const PartContext&) { return make_usb(e, true); }},
      {"source",
       "5dt-usb-libusb",
       {"vendor", "product", "silence_ms", "retry_ms", "realtime", "left_order"},
       [](const BoardEntry& e, const PartContext&) { return make_usb(e, false); }},
      {"source",
       "5dt-usb-replay",
       {"file", "realtime", "loop", "silence_ms"},
       [](const BoardEntry& e, const PartContext&) { return make_replay(e); }},
      {"source", "5dt-serial", serial_keys(),
       [](const BoardEntry& e, const PartContext&) { return make_serial(e); }},
      {"source", "iio-adc", kIioKeys,
       [](const BoardEntry& e, const PartContext& c) { return make_iio(c.board, e); }},
  };
  return types;
}

namespace {
std::unique_ptr<GloveSource> make_source(const Board* board, const BoardEntry& e) {
  PartContext context;
  context.board = board;
  return make_known_part(source_types(), e, context);
}
}  // namespace

std::unique_ptr<GloveSource> make_input_source(const BoardEntry& entry) {
  return make_source(nullptr, entry);
}

std::unique_ptr<GloveSource> make_input_source(const Board& board) {
  return make_source(&board, board.source());
}

std::unique_ptr<GloveSource> make_input_source(const Board& board, const BoardEntry& entry) {
  return make_source(&board, entry);
}

std::unique_ptr<GloveSource> require_input_source(const Board& board) {
  auto source = make_input_source(board);
  if (!source)
    throw BoardError(board.source().where() + ": source type '" + board.source().type +
                     "' is not a glove input (try the bridge for simulated sources)");
  return source;
}

std::unique_ptr<Button> make_gpio_button(const BoardEntry& e) {
  if (e.keyword != "gpio" || e.type != "button") return nullptr;
  return std::make_unique<GpioButton>(parse_gpio_entry(e));
}

std::unique_ptr<StatusLed> make_gpio_led(const BoardEntry& e) {
  if (e.keyword != "gpio" || e.type != "led") return nullptr;
  return std::make_unique<GpioLed>(parse_gpio_entry(e));
}

bool check_input_entry(const Board& board, const BoardEntry& e) {
  if (e.keyword == "source") {
    // Builds the source (which opens nothing) so every option is checked.
    return make_source(&board, e) != nullptr;
  }
  if (e.keyword == "gpio") {
    if (e.type != "button" && e.type != "led") return false;
    parse_gpio_entry(e);
    return true;
  }
  if (e.keyword == "adc") {
    // Consumed by an iio-adc source, which checks them when it is built.
    const BoardEntry* src = nullptr;
    for (const auto* s : board.all("source")) src = s;
    if (!src || src->type != "iio-adc") e.refuse("adc lines need an iio-adc source");
    inputs::iio_options_for(&board, *src);
    return true;
  }
  return false;
}

}  // namespace glovebridge::hal::inputs
