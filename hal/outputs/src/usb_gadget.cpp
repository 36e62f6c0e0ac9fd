#include "glovebridge/hal/outputs/usb_gadget.hpp"

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>
#include <usbg/function/hid.h>
#include <usbg/function/serial.h>
#include <usbg/usbg.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <memory>
#include <vector>

namespace glovebridge::hal::outputs {
namespace {

// usbg_state owns every handle the library gives out.
struct StateCloser {
  void operator()(usbg_state* s) const { usbg_cleanup(s); }
};
using State = std::unique_ptr<usbg_state, StateCloser>;

[[noreturn]] void fail(const std::string& what, int rc) {
  throw GadgetError("usb gadget: " + what + ": " + usbg_strerror(static_cast<usbg_error>(rc)));
}

State open_state(const GadgetConfig& c) {
  const std::string why = "cannot open configfs at " + c.configfs +
                          " (is it mounted and is the libcomposite module loaded?)";
  // usbg_init prints its own "usbg_init() ... couldn't init gadget state" to
  // stderr before it fails on a missing usb_gadget folder: look first, and
  // say it once, ourselves.
  struct stat st {};
  if (::stat((c.configfs + "/usb_gadget").c_str(), &st) != 0)
    throw GadgetError("usb gadget: " + why + ": " + std::strerror(errno));
  usbg_state* s = nullptr;
  const int rc = usbg_init(c.configfs.c_str(), &s);
  if (rc != USBG_SUCCESS) fail(why, rc);
  return State(s);
}

bool remove_existing(usbg_state* s, const std::string& name) {
  usbg_gadget* g = usbg_get_gadget(s, name.c_str());
  if (g == nullptr) return false;
  // Unbinding first makes the host see a clean disconnect; a gadget that is not
  // bound answers with an error we can ignore.
  usbg_disable_gadget(g);
  const int rc = usbg_rm_gadget(g, USBG_RM_RECURSE);
  if (rc != USBG_SUCCESS) fail("cannot remove gadget " + name, rc);
  return true;
}

// One HID function (interface) per hand, right first: "usb0", "usb1". Each
// carries its hand's one-glove descriptor, so the host's hid-input makes a
// joystick per hand (one descriptor with both hands' joystick collections
// gets only the first one's axes mapped: seen in the qemu guest, abs=1f).
std::vector<core::Hand> hands_of(core::HandMask m) {
  std::vector<core::Hand> out;
  if (m & core::kRightHand) out.push_back(core::Hand::right);
  if (m & core::kLeftHand) out.push_back(core::Hand::left);
  return out;
}

GadgetNodes create(const GadgetConfig& c, usbg_state* s, std::string& udc_name) {
  remove_existing(s, c.name);
  if (!c.hid && c.serial_ports == 0) throw GadgetError("usb gadget: no function to make");

  usbg_gadget_attrs g_attrs{};
  g_attrs.bcdUSB = 0x0200;
  if (c.serial_ports > 0) {
    // ACM's two interfaces are tied by an interface association descriptor
    // (f_acm writes it); a device carrying one says so with class 0xEF
    // "miscellaneous", subclass 2, protocol 1 (USB-IF's "Interface
    // Association Descriptor Device Class Code and Use Model"), and Windows'
    // composite driver (usbccgp) then groups the pair into one COM port
    // (Microsoft, "Enumeration of interface collections on USB composite
    // devices"), beside the HID interfaces.
    g_attrs.bDeviceClass = 0xEF;
    g_attrs.bDeviceSubClass = 0x02;
    g_attrs.bDeviceProtocol = 0x01;
  } else {
    g_attrs.bDeviceClass = 0;  // class per interface
  }
  g_attrs.bMaxPacketSize0 = 64;
  g_attrs.idVendor = c.vendor_id;
  g_attrs.idProduct = c.product_id;
  g_attrs.bcdDevice = 0x0100;
  std::string manufacturer = c.manufacturer, product = c.product, serial = c.serial;
  usbg_gadget_strs g_strs{manufacturer.data(), product.data(), serial.data()};

  usbg_gadget* g = nullptr;
  int rc = usbg_create_gadget(s, c.name.c_str(), &g_attrs, &g_strs, &g);
  if (rc != USBG_SUCCESS) fail("cannot create gadget " + c.name, rc);

  const std::vector<core::Hand> hands =
      c.hid ? hands_of(c.hands ? c.hands : core::kRightHand) : std::vector<core::Hand>{};
  std::vector<usbg_function*> functions;
  for (std::size_t i = 0; i < hands.size(); ++i) {
    // The kernel copies the descriptor when it is written; the library wants a
    // mutable pointer, so hand it a copy.
    const auto desc = hid::report_descriptor(core::hand_bit(hands[i]));
    std::vector<char> desc_copy(desc.begin(), desc.end());
    usbg_f_hid_attrs f_attrs{};
    f_attrs.protocol = 0;  // none (not a boot keyboard or mouse)
    f_attrs.subclass = 0;  // no boot interface
    f_attrs.report_length = static_cast<unsigned>(hid::kMaxReportSize);
    f_attrs.report_desc.desc = desc_copy.data();
    f_attrs.report_desc.len = static_cast<unsigned>(desc_copy.size());
    usbg_function* f = nullptr;
    const std::string instance = "usb" + std::to_string(i);
    rc = usbg_create_function(g, USBG_F_HID, instance.c_str(), &f_attrs, &f);
    if (rc != USBG_SUCCESS) {
      usbg_rm_gadget(g, USBG_RM_RECURSE);
      fail("cannot create the hid function (is usb_f_hid available?)", rc);
    }
    functions.push_back(f);
  }
  // The serial ports after the HID functions, so that the HID interfaces keep
  // their numbers (0 right, 1 left) whether a port is there or not.
  std::vector<usbg_function*> serials;
  for (int i = 0; i < c.serial_ports; ++i) {
    usbg_function* f = nullptr;
    const std::string instance = "gs" + std::to_string(i);
    rc = usbg_create_function(g, USBG_F_ACM, instance.c_str(), nullptr, &f);
    if (rc != USBG_SUCCESS) {
      usbg_rm_gadget(g, USBG_RM_RECURSE);
      fail("cannot create the acm (serial) function (is usb_f_acm available?)", rc);
    }
    serials.push_back(f);
  }

  std::string label = "glovebridge";
  usbg_config_attrs c_attrs{};
  c_attrs.bmAttributes = 0x80;                                        // bus powered
  c_attrs.bMaxPower = static_cast<std::uint8_t>(c.max_power_ma / 2);  // in 2 mA units
  usbg_config_strs c_strs{label.data()};
  usbg_config* cfg = nullptr;
  rc = usbg_create_config(g, 1, "c", &c_attrs, &c_strs, &cfg);
  for (std::size_t i = 0; i < functions.size() && rc == USBG_SUCCESS; ++i) {
    const std::string link = "hid.usb" + std::to_string(i);
    rc = usbg_add_config_function(cfg, link.c_str(), functions[i]);
  }
  for (std::size_t i = 0; i < serials.size() && rc == USBG_SUCCESS; ++i) {
    const std::string link = "acm.gs" + std::to_string(i);
    rc = usbg_add_config_function(cfg, link.c_str(), serials[i]);
  }
  if (rc != USBG_SUCCESS) {
    usbg_rm_gadget(g, USBG_RM_RECURSE);
    fail("cannot create the configuration", rc);
  }

  usbg_udc* udc = c.udc.empty() ? usbg_get_first_udc(s) : usbg_get_udc(s, c.udc.c_str());
  if (udc == nullptr) {
    usbg_rm_gadget(g, USBG_RM_RECURSE);
    throw GadgetError("usb gadget: no USB device controller " +
                      (c.udc.empty() ? std::string("found in /sys/class/udc") : "named " + c.udc) +
                      " (on a PC for testing: modprobe dummy_hcd)");
  }
  rc = usbg_enable_gadget(g, udc);
  if (rc != USBG_SUCCESS) {
    usbg_rm_gadget(g, USBG_RM_RECURSE);
    fail("cannot bind the gadget to its UDC", rc);
  }
  udc_name = usbg_get_udc_name(udc);

  GadgetNodes nodes;
  for (usbg_function* f : functions) {
    dev_t dev{};
    rc = usbg_f_hid_get_dev(usbg_to_hid_function(f), &dev);
    if (rc != USBG_SUCCESS) fail("cannot read the hid function's device number", rc);
    nodes.hid.push_back("/dev/hidg" + std::to_string(minor(dev)));
  }
  for (usbg_function* f : serials) {
    int port = -1;
    rc = usbg_f_serial_get_port_num(usbg_to_serial_function(f), &port);
    if (rc != USBG_SUCCESS) fail("cannot read the acm function's port number", rc);
    nodes.serial.push_back("/dev/ttyGS" + std::to_string(port));
  }
  return nodes;
}

// The HID functions of a gadget made elsewhere, checked against what this
// config would make: one per hand, in instance order (usb0 right, usb1 left),
// each with its hand's descriptor, and bound to the UDC asked for.
std::vector<std::string> adopt(const GadgetConfig& c, usbg_gadget* g, std::string& udc_name) {
  const std::string whose =
      "gadget " + c.name + " (made by someone else, glovebridge-gadget.service?)";
  std::vector<std::pair<std::string, usbg_function*>> hid;
  for (usbg_function* f = usbg_get_first_function(g); f != nullptr; f = usbg_get_next_function(f))
    if (usbg_get_function_type(f) == USBG_F_HID) hid.emplace_back(usbg_get_function_instance(f), f);
  std::sort(hid.begin(), hid.end());
  const std::vector<core::Hand> hands = hands_of(c.hands ? c.hands : core::kRightHand);
  if (hid.size() != hands.size())
    throw GadgetError("usb gadget: " + whose + " has " + std::to_string(hid.size()) +
                      " HID functions, this board needs " + std::to_string(hands.size()) +
                      " (one per glove); restart glovebridge-gadget.service with this board");
  std::vector<std::string> paths;
  for (std::size_t i = 0; i < hid.size(); ++i) {
    usbg_f_hid_attrs a{};
    const int rc = usbg_f_hid_get_attrs(usbg_to_hid_function(hid[i].second), &a);
    if (rc != USBG_SUCCESS) fail("cannot read " + whose + "'s hid function", rc);
    const auto want = hid::report_descriptor(core::hand_bit(hands[i]));
    const bool same = a.report_desc.len == want.size() &&
                      std::memcmp(a.report_desc.desc, want.data(), want.size()) == 0;
    usbg_f_hid_cleanup_attrs(&a);
    if (!same)
      throw GadgetError("usb gadget: " + whose + ": hid." + hid[i].first + " has another report " +
                        "descriptor than this version's " + core::hand_name(hands[i]) +
                        " hand; restart glovebridge-gadget.service");
    paths.push_back("/dev/hidg" + std::to_string(minor(a.dev)));
  }
  usbg_udc* udc = usbg_get_gadget_udc(g);
  if (udc == nullptr) throw GadgetError("usb gadget: " + whose + " is not bound to a UDC");
  udc_name = usbg_get_udc_name(udc);
  if (!c.udc.empty() && c.udc != udc_name)
    throw GadgetError("usb gadget: " + whose + " is bound to " + udc_name +
                      ", the board says udc=" + c.udc);
  return paths;
}

}  // namespace

GadgetNodes gadget_up(const GadgetConfig& config) {
  State s = open_state(config);
  std::string udc;
  return create(config, s.get(), udc);
}

bool gadget_down(const GadgetConfig& config) {
  State s = open_state(config);
  return remove_existing(s.get(), config.name);
}

UsbHidGadget::UsbHidGadget(GadgetConfig config) : config_(std::move(config)) {
  State s = open_state(config_);
  usbg_gadget* g = usbg_get_gadget(s.get(), config_.name.c_str());
  const std::string dir = config_.configfs + "/usb_gadget/" + config_.name;
  if (g != nullptr && ::access(dir.c_str(), W_OK) != 0) {
    // A gadget of this name that this process may not change (made as root by
    // glovebridge-gadget.service, for the bridge that runs as its own user
    // under a read-only /sys): it was made for this board, so use it as it is
    // and leave it in place at exit. Anyone who may change it (root, as
    // before) replaces it, a stale one included.
    device_paths_ = adopt(config_, g, udc_);
    owned_ = false;
    return;
  }
  device_paths_ = create(config_, s.get(), udc_).hid;
}

UsbHidGadget::~UsbHidGadget() {
  if (!owned_) return;
  try {
    gadget_down(config_);
  } catch (const GadgetError&) {
    // Nothing sensible to do while unwinding; the next start removes a stale gadget.
  }
}

}  // namespace glovebridge::hal::outputs
