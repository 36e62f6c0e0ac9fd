#include "glovebridge/hal/outputs/output_factory.hpp"

#include <cerrno>
#include <cstring>

#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/outputs/can_sink.hpp"
#include "glovebridge/hal/outputs/hid_sink.hpp"
#include "glovebridge/hal/outputs/opengloves_sink.hpp"
#include "glovebridge/hal/outputs/usb_gadget.hpp"

namespace glovebridge::hal {
namespace {

const Clock& system_clock() {
  static const MonotonicClock clock;
  return clock;
}

[[noreturn]] void refuse(const BoardEntry& e, const std::string& why) {
  throw BoardError(e.where() + ": sink " + e.type + ": " + why);
}

bool get_bool(const BoardEntry& e, const std::string& key, bool fallback) {
  const auto v = e.get(key);
  if (!v) return fallback;
  if (*v == "yes" || *v == "true" || *v == "on" || *v == "1") return true;
  if (*v == "no" || *v == "false" || *v == "off" || *v == "0") return false;
  refuse(e, key + "=" + *v + " is not yes or no");
}

std::uint16_t get_u16(const BoardEntry& e, const std::string& key, std::uint16_t fallback) {
  const long v = e.get_int(key, fallback);
  if (v < 0 || v > 0xFFFF) refuse(e, key + "= must be 0..0xFFFF");
  return static_cast<std::uint16_t>(v);
}

can::Layout can_layout(const BoardEntry& e) {
  can::Layout l;
  const long base = e.get_int("base", can::kDefaultBaseId);
  l.extended = get_bool(e, "extended", false);
  l.fd = get_bool(e, "fd", false);
  l.brs = get_bool(e, "brs", false);
  if (l.brs && !l.fd) refuse(e, "brs=yes needs fd=yes");
  if (base < 0) refuse(e, "base= must not be negative");
  l.base_id = static_cast<std::uint32_t>(base);
  try {
    can::check_layout(l);
  } catch (const std::invalid_argument& ex) {
    refuse(e, ex.what());
  }
  return l;
}

// A HID sink that owns its configfs gadget: the gadget goes when the sink goes.
class GadgetHidSink final : public PoseSink {
 public:
  GadgetHidSink(std::unique_ptr<UsbHidGadget> gadget, std::unique_ptr<HidSink> sink)
      : gadget_(std::move(gadget)), sink_(std::move(sink)) {}
  ~GadgetHidSink() override {
    sink_.reset();  // close /dev/hidgN before the gadget is removed
    gadget_.reset();
  }
  void publish(const Pose& pose) override { sink_->publish(pose); }
  void poll() override { sink_->poll(); }
  SinkStats stats() const override { return sink_->stats(); }
  std::string describe() const override {
    return sink_->describe() + " [gadget on " + gadget_->udc() + "]";
  }

 private:
  std::unique_ptr<UsbHidGadget> gadget_;
  std::unique_ptr<HidSink> sink_;
};

std::unique_ptr<PoseSink> make_hid_gadget(const BoardEntry& e) {
  e.check_keys({"manage", "device", "udc", "vid", "pid", "serial", "name", "configfs", "curl"});
  const bool curl = get_bool(e, "curl", true);
  if (!get_bool(e, "manage", true)) {
    // The gadget is made elsewhere (a init script, `glovebridge-gadget up`).
    auto port = make_path_report_port(e.get_or("device", "/dev/hidg0"), false);
    return std::make_unique<HidSink>(std::move(port), system_clock(), 1'000'000, curl);
  }
  GadgetConfig c;
  c.udc = e.get_or("udc", "");
  c.vendor_id = get_u16(e, "vid", c.vendor_id);
  c.product_id = get_u16(e, "pid", c.product_id);
  c.serial = e.get_or("serial", c.serial);
  c.name = e.get_or("name", c.name);
  c.configfs = e.get_or("configfs", c.configfs);
  if (e.get("device")) refuse(e, "device= is only for manage=no (the gadget names its node)");
  std::unique_ptr<UsbHidGadget> gadget;
  try {
    gadget = std::make_unique<UsbHidGadget>(c);
  } catch (const GadgetError& ex) {
    refuse(e, ex.what());
  }
  // devtmpfs creates /dev/hidgN when the function binds; until it exists the
  // sink's port counts as gone and is retried once a second.
  auto port = make_path_report_port(gadget->device_path(), false);
  auto sink = std::make_unique<HidSink>(std::move(port), system_clock(), 1'000'000, curl);
  return std::make_unique<GadgetHidSink>(std::move(gadget), std::move(sink));
}

std::unique_ptr<PoseSink> make_hid_file(const BoardEntry& e) {
  e.check_keys({"path", "socket", "curl"});
  const auto path = e.get("path");
  const auto socket = e.get("socket");
  if (path.has_value() == socket.has_value()) refuse(e, "give exactly one of path= or socket=");
  auto port = path ? make_path_report_port(*path, true) : make_socket_report_port(*socket);
  return std::make_unique<HidSink>(std::move(port), system_clock(), 1'000'000,
                                   get_bool(e, "curl", true));
}

std::unique_ptr<PoseSink> make_can(const BoardEntry& e) {
  e.check_keys({"iface", "base", "extended", "fd", "brs", "fallback-log"});
  const std::string iface = e.require("iface");
  const can::Layout layout = can_layout(e);
  auto port = make_socketcan_port(iface, layout.fd);
  const int rc = port->open();
  if (rc == EAFNOSUPPORT || rc == EPROTONOSUPPORT) {
    // This kernel has no CAN at all: only a log can stand in.
    const auto log = e.get("fallback-log");
    if (!log) {
      refuse(e, "this kernel has no SocketCAN (" + std::string(std::strerror(rc)) +
                    "); add fallback-log=FILE to write a candump log instead");
    }
    return std::make_unique<CanSink>(make_candump_log_port(*log, iface, system_clock()), layout,
                                     system_clock());
  }
  if (rc == EMSGSIZE)
    refuse(e, iface + " is not a CAN FD interface (ip link set " + iface + " type can ... fd on)");
  // Any other failure (no such interface yet, link down) is retried by the sink.
  return std::make_unique<CanSink>(std::move(port), layout, system_clock());
}

std::unique_ptr<PoseSink> make_can_log(const BoardEntry& e) {
  e.check_keys({"path", "iface", "base", "extended", "fd", "brs"});
  const std::string path = e.require("path");
  const can::Layout layout = can_layout(e);
  auto port = make_candump_log_port(path, e.get_or("iface", "can0"), system_clock());
  if (const int rc = port->open(); rc != 0) {
    refuse(e, "cannot open " + path + ": " + std::strerror(rc));
  }
  return std::make_unique<CanSink>(std::move(port), layout, system_clock());
}

std::unique_ptr<PoseSink> make_opengloves(const BoardEntry& e) {
  e.check_keys({"device", "pty", "link", "hand", "joints"});
  OpenGlovesOptions o;
  o.create_pty = get_bool(e, "pty", false);
  o.device = e.get_or("device", "");
  o.pty_link = e.get_or("link", "");
  o.joints = get_bool(e, "joints", true);
  const std::string hand = e.get_or("hand", "right");
  if (hand == "right") {
    o.hand = opengloves::Hand::right;
  } else if (hand == "left") {
    o.hand = opengloves::Hand::left;
  } else {
    refuse(e, "hand=" + hand + " is not left or right");
  }
  if (o.create_pty == !o.device.empty()) refuse(e, "give exactly one of device= or pty=yes");
  if (!o.create_pty && !o.pty_link.empty()) refuse(e, "link= needs pty=yes");
  try {
    return std::make_unique<OpenGlovesSink>(o, system_clock());
  } catch (const std::runtime_error& ex) {
    refuse(e, ex.what());
  }
}

}  // namespace

std::unique_ptr<PoseSink> make_output_sink(const BoardEntry& entry) {
  if (entry.keyword != "sink") return nullptr;
  if (entry.type == "hid-gadget") return make_hid_gadget(entry);
  if (entry.type == "hid-file") return make_hid_file(entry);
  if (entry.type == "can") return make_can(entry);
  if (entry.type == "can-log") return make_can_log(entry);
  if (entry.type == "opengloves") return make_opengloves(entry);
  return nullptr;
}

}  // namespace glovebridge::hal
