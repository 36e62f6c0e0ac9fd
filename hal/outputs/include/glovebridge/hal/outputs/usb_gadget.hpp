#pragma once
// The USB gadget, set up through configfs with libusbgx: a HID function per
// hand and, for OpenGloves on the gadget's serial port, ACM functions
// (/dev/ttyGSN on the board, a COM port or /dev/ttyACMN on the PC).
//
// Why libusbgx rather than writing configfs by hand: configfs must be built and,
// above all, torn down in a strict order (unbind the UDC, remove the function
// links from the configs, then strings, configs, functions, the gadget); the
// library knows that order (usbg_rm_gadget with USBG_RM_RECURSE) and is packaged
// in Debian (libusbgx-dev). See docs/HID.md.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "glovebridge/hal/outputs/hid_report.hpp"

namespace glovebridge::hal::outputs {

struct GadgetConfig {
  std::string name = "glovebridge";             // /sys/kernel/config/usb_gadget/<name>
  std::string configfs = "/sys/kernel/config";  // where configfs is mounted
  std::string udc;                              // empty: the first UDC found
  std::uint16_t vendor_id = hid::kDefaultVendorId;
  std::uint16_t product_id = hid::kDefaultProductId;
  std::string manufacturer = "glovebridge";
  std::string product = "glovebridge data glove";
  std::string serial = "0001";
  int max_power_ma = 100;
  // The gloves: one HID function (interface, /dev/hidgN) per hand, right
  // first, each with its hand's descriptor (report ids 1-2 right, 3-4 left).
  core::HandMask hands = core::kRightHand;
  bool hid = true;  // no: no HID function at all (serial ports only)
  // ACM (CDC serial) functions, each a /dev/ttyGSN on the board: OpenGloves'
  // port (docs/OPENGLOVES.md). The kernel numbers them from the first free
  // port, so on a board with no other serial gadget they are ttyGS0..N-1.
  int serial_ports = 0;
};

// The device nodes of a gadget's functions.
struct GadgetNodes {
  std::vector<std::string> hid;     // /dev/hidgN, one per hand, right first
  std::vector<std::string> serial;  // /dev/ttyGSN, one per ACM function, in order
};

class GadgetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// RAII: the constructor creates and binds the gadget (removing a stale one of the
// same name first, left by a crash); the destructor unbinds and removes it.
// A gadget of the name that this process may not change (made as root by
// glovebridge-gadget.service for the unprivileged bridge) is used as it is,
// after checking its HID functions and UDC, and left in place.
class UsbHidGadget {
 public:
  explicit UsbHidGadget(GadgetConfig config);  // throws GadgetError
  ~UsbHidGadget();
  UsbHidGadget(const UsbHidGadget&) = delete;
  UsbHidGadget& operator=(const UsbHidGadget&) = delete;

  // "/dev/hidgN" of each hand's function (right first), from the minor
  // numbers configfs reports.
  const std::vector<std::string>& device_paths() const { return device_paths_; }
  const std::string& device_path() const { return device_paths_.front(); }
  const std::string& udc() const { return udc_; }

 private:
  GadgetConfig config_;
  std::vector<std::string> device_paths_;
  std::string udc_;
  bool owned_ = true;
};

// Creates the gadget without owning it (for `glovebridge-gadget up`); returns
// its functions' device nodes. Throws GadgetError.
GadgetNodes gadget_up(const GadgetConfig& config);
// Unbinds and removes the gadget if it exists. Returns false if there was none.
bool gadget_down(const GadgetConfig& config);

}  // namespace glovebridge::hal::outputs
