#include "glovebridge/hal/outputs/output_factory.hpp"

#include <cerrno>
#include <cstring>

#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/outputs/can_sink.hpp"
#include "glovebridge/hal/outputs/hid_sink.hpp"
#include "glovebridge/hal/outputs/json_sink.hpp"
#include "glovebridge/hal/outputs/live_view.hpp"
#include "glovebridge/hal/outputs/opengloves_sink.hpp"
#include "glovebridge/hal/outputs/usb_gadget.hpp"
#include "glovebridge/hal/outputs/web_part.hpp"
#include "glovebridge/hal/serial_speed.hpp"

namespace glovebridge::hal::outputs {
namespace {

std::uint16_t get_u16(const BoardEntry& e, const std::string& key, std::uint16_t fallback) {
  return static_cast<std::uint16_t>(e.get_int(key, fallback, 0, 0xFFFF));
}

can::Layout can_layout(const BoardEntry& e) {
  can::Layout l;
  // 29 bits at most (an extended id); check_layout() refines it for the layout.
  const long base = e.get_int("base", can::kDefaultBaseId, 0, 0x1FFFFFFF);
  l.extended = e.get_bool("extended", false);
  // The left hand's frames: where the board says, else next to the right hand's.
  const auto left_default = can::default_left_base(static_cast<std::uint32_t>(base), l.extended);
  l.left_base_id = static_cast<std::uint32_t>(
      e.get_int("left_base", static_cast<long>(left_default), 0, 0x1FFFFFFF));
  l.fd = e.get_bool("fd", false);
  l.brs = e.get_bool("brs", false);
  if (l.brs && !l.fd) e.refuse("brs=yes needs fd=yes");
  l.base_id = static_cast<std::uint32_t>(base);
  try {
    can::check_layout(l);
  } catch (const std::invalid_argument& ex) {
    e.refuse(ex.what());
  }
  return l;
}

// The HID sink of a gadget: one HidSink per hand's interface (/dev/hidgN),
// each pose to its hand's, and the configfs gadget owned when the bridge made
// it (it goes when the sink goes).
class GadgetHidSink final : public PoseSink {
 public:
  GadgetHidSink(std::unique_ptr<UsbHidGadget> gadget,
                std::unique_ptr<HidSink> per_hand[core::kMaxHands])
      : gadget_(std::move(gadget)) {
    for (int h = 0; h < core::kMaxHands; ++h) sinks_[h] = std::move(per_hand[h]);
  }
  ~GadgetHidSink() override {
    for (auto& s : sinks_) s.reset();  // close /dev/hidgN before the gadget is removed
    gadget_.reset();
  }
  void publish(const Pose& pose) override {
    if (auto& s = sinks_[static_cast<int>(pose.hand)]) s->publish(pose);
  }
  void poll() override {
    for (auto& s : sinks_)
      if (s) s->poll();
  }
  SinkStats stats() const override {
    SinkStats t;
    for (const auto& s : sinks_) {
      if (!s) continue;
      const SinkStats k = s->stats();
      t.sent += k.sent;
      t.dropped += k.dropped;
      t.errors += k.errors;
    }
    return t;
  }
  std::string describe() const override {
    std::string d;
    for (int h = 0; h < core::kMaxHands; ++h) {
      if (!sinks_[h]) continue;
      if (!d.empty()) d += ", ";
      if (sinks_[0] && sinks_[1]) d += std::string(core::kHandNames[h]) + " ";
      d += sinks_[h]->describe();
    }
    return gadget_ ? d + " [gadget on " + gadget_->udc() + "]" : d;
  }

 private:
  std::unique_ptr<UsbHidGadget> gadget_;
  std::unique_ptr<HidSink> sinks_[core::kMaxHands];
};

std::unique_ptr<PoseSink> make_hid_gadget(const BoardEntry& e, const Clock& clock,
                                          core::HandMask hands) {
  const bool curl = e.get_bool("curl", true);
  std::unique_ptr<HidSink> sinks[core::kMaxHands];
  auto sink_on = [&](const std::string& path) {
    return std::make_unique<HidSink>(make_path_report_port(path, false), clock, 1'000'000, curl);
  };
  if (!e.get_bool("manage", true)) {
    // The gadget is made elsewhere (a init script, `glovebridge-gadget up
    // --hands ...`): a node per hand, in its order (right first).
    std::string first = e.get_or("device", "/dev/hidg0");
    if (hands == core::kBothHands) {
      sinks[0] = sink_on(first);
      sinks[1] = sink_on(e.get_or("left_device", "/dev/hidg1"));
    } else {
      if (e.get("left_device")) e.refuse("left_device= is for a board with two gloves");
      sinks[hands == core::kLeftHand ? 1 : 0] = sink_on(first);
    }
    return std::make_unique<GadgetHidSink>(nullptr, sinks);
  }
  GadgetConfig c;
  c.udc = e.get_or("udc", "");
  c.vendor_id = get_u16(e, "vid", c.vendor_id);
  c.product_id = get_u16(e, "pid", c.product_id);
  c.serial = e.get_or("serial", c.serial);
  c.name = e.get_or("name", c.name);
  c.configfs = e.get_or("configfs", c.configfs);
  c.hands = hands;
  if (e.get("device") || e.get("left_device"))
    e.refuse("device= and left_device= are only for manage=no (the gadget names its nodes)");
  std::unique_ptr<UsbHidGadget> gadget;
  try {
    gadget = std::make_unique<UsbHidGadget>(c);
  } catch (const GadgetError& ex) {
    e.refuse(ex.what());
  }
  // devtmpfs creates /dev/hidgN when the function binds; until it exists the
  // sink's port counts as gone and is retried once a second.
  const auto& paths = gadget->device_paths();
  std::size_t next = 0;
  for (int h = 0; h < core::kMaxHands; ++h)
    if (hands & core::hand_bit(static_cast<core::Hand>(h))) sinks[h] = sink_on(paths.at(next++));
  return std::make_unique<GadgetHidSink>(std::move(gadget), sinks);
}

std::unique_ptr<PoseSink> make_hid_file(const BoardEntry& e, const Clock& clock) {
  const auto path = e.get("path");
  const auto socket = e.get("socket");
  if (path.has_value() == socket.has_value()) e.refuse("give exactly one of path= or socket=");
  auto port = path ? make_path_report_port(*path, true) : make_socket_report_port(*socket);
  return std::make_unique<HidSink>(std::move(port), clock, 1'000'000, e.get_bool("curl", true));
}

std::unique_ptr<PoseSink> make_can(const BoardEntry& e, const Clock& clock) {
  const std::string iface = e.require("iface");
  const can::Layout layout = can_layout(e);
  auto port = make_socketcan_port(iface, layout.fd);
  const int rc = port->open();
  if (rc == EAFNOSUPPORT || rc == EPROTONOSUPPORT) {
    // This kernel has no CAN at all: only a log can stand in.
    const auto log = e.get("fallback-log");
    if (!log) {
      e.refuse("this kernel has no SocketCAN (" + std::string(std::strerror(rc)) +
               "); add fallback-log=FILE to write a candump log instead");
    }
    return std::make_unique<CanSink>(make_candump_log_port(*log, iface, clock), layout, clock);
  }
  if (rc == EMSGSIZE)
    e.refuse(iface + " is not a CAN FD interface (ip link set " + iface + " type can ... fd on)");
  // Any other failure (no such interface yet, link down) is retried by the sink.
  return std::make_unique<CanSink>(std::move(port), layout, clock);
}

std::unique_ptr<PoseSink> make_can_log(const BoardEntry& e, const Clock& clock) {
  const std::string path = e.require("path");
  const can::Layout layout = can_layout(e);
  auto port = make_candump_log_port(path, e.get_or("iface", "can0"), clock);
  if (const int rc = port->open(); rc != 0) {
    e.refuse("cannot open " + path + ": " + std::strerror(rc));
  }
  return std::make_unique<CanSink>(std::move(port), layout, clock);
}

std::unique_ptr<PoseSink> make_opengloves(const BoardEntry& e, const Clock& clock,
                                          core::HandMask hands) {
  OpenGlovesOptions o;
  o.create_pty = e.get_bool("pty", false);
  o.device = e.get_or("device", "");
  o.pty_link = e.get_or("link", "");
  o.joints = e.get_bool("joints", true);
  o.seq = e.get_bool("seq", false);
  o.legacy = e.get_bool("legacy", false);
  o.pace = e.get_bool("pace", true);
  // An OpenGloves adapter's rates: 9600 up (the driver's default is 115200).
  constexpr int kLowest = 9600, kHighest = 921600;
  o.baud = static_cast<int>(e.get_int("baud", 115200, kLowest, kHighest));
  if (!is_standard_baud(o.baud))
    e.refuse("baud=" + std::to_string(o.baud) + " is not a standard rate (" +
             standard_bauds(kLowest, kHighest) + ")");
  // The port serves one hand: the board's only one unless hand= says.
  if (hands == core::kBothHands && !e.get("hand"))
    e.refuse(
        "two gloves: say which hand this port serves (hand=left or hand=right; one port each)");
  const std::string hand = e.get_or("hand", hands == core::kLeftHand ? "left" : "right");
  if (hand == "right") {
    o.hand = core::Hand::right;
  } else if (hand == "left") {
    o.hand = core::Hand::left;
  } else {
    e.refuse("hand=" + hand + " is not left or right");
  }
  if ((hands & core::hand_bit(o.hand)) == 0)
    e.refuse("hand=" + hand + ": the board has no " + hand +
             " glove (a source line says hand=" + hand + " for one)");
  if (o.create_pty == !o.device.empty()) e.refuse("give exactly one of device= or pty=yes");
  if (!o.create_pty && !o.pty_link.empty()) e.refuse("link= needs pty=yes");
  try {
    return std::make_unique<OpenGlovesSink>(o, clock);
  } catch (const std::runtime_error& ex) {
    e.refuse(ex.what());
  }
}

// The title a view shows: the program and the board.
std::string view_title(const PartContext& c) {
  return c.board ? "glovebridge " + c.board->name : "glovebridge";
}

}  // namespace

const PartTypes<PoseSink>& sink_types() {
  static const PartTypes<PoseSink> types = {
      {"sink",
       "hid-gadget",
       {"manage", "device", "left_device", "udc", "vid", "pid", "serial", "name", "configfs",
        "curl"},
       [](const BoardEntry& e, const PartContext& c) {
         return make_hid_gadget(e, *c.clock, c.hands);
       }},
      {"sink",
       "hid-file",
       {"path", "socket", "curl"},
       [](const BoardEntry& e, const PartContext& c) { return make_hid_file(e, *c.clock); }},
      {"sink",
       "can",
       {"iface", "base", "left_base", "extended", "fd", "brs", "fallback-log"},
       [](const BoardEntry& e, const PartContext& c) { return make_can(e, *c.clock); }},
      {"sink",
       "can-log",
       {"path", "iface", "base", "left_base", "extended", "fd", "brs"},
       [](const BoardEntry& e, const PartContext& c) { return make_can_log(e, *c.clock); }},
      {"sink",
       "opengloves",
       {"device", "pty", "link", "hand", "joints", "seq", "legacy", "baud", "pace"},
       [](const BoardEntry& e, const PartContext& c) {
         return make_opengloves(e, *c.clock, c.hands);
       }},
      // The JSON lines on stdout; on a terminal the bridge shows the live view
      // (a `view live` entry) in its place.
      {"sink",
       "json",
       {},
       [](const BoardEntry&, const PartContext& c) -> std::unique_ptr<PoseSink> {
         return std::make_unique<JsonLinesSink>(stdout, c.motion_names);
       }},
      {"view",
       "live",
       {},
       [](const BoardEntry&, const PartContext& c) -> std::unique_ptr<PoseSink> {
         return std::make_unique<LiveView>(stdout, c.motion_names, view_title(c), c.hands);
       }},
      web_sink_type(),
  };
  return types;
}

std::unique_ptr<PoseSink> make_output_sink(const BoardEntry& entry, const Clock& clock,
                                           core::HandMask hands) {
  PartContext context;
  context.clock = &clock;
  context.hands = hands;
  return make_known_part(sink_types(), entry, context);
}

}  // namespace glovebridge::hal::outputs
