#pragma once
// The USB HID gadget, set up through configfs with libusbgx.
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
};

class GadgetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// RAII: the constructor creates and binds the gadget (removing a stale one of the
// same name first, left by a crash); the destructor unbinds and removes it.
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
};

// Creates the gadget without owning it (for `glovebridge-gadget up`); returns the
// /dev/hidgN path of each hand's function. Throws GadgetError.
std::vector<std::string> gadget_up(const GadgetConfig& config);
// Unbinds and removes the gadget if it exists. Returns false if there was none.
bool gadget_down(const GadgetConfig& config);

}  // namespace glovebridge::hal::outputs
