#pragma once
// The 5DT Data Glove 5/14 Ultra over USB: a HID device (vendor 0x5D70) that sends
// 64-byte input reports. Facts from VRPN's vrpn_Analog_5dtUSB driver (see
// docs/INPUTS.md): the first 32 bytes are sixteen big-endian 16-bit words holding
// 12-bit values; a 5-sensor glove's thumb..little are words 0, 3, 6, 9, 12.
// The product id says which glove it is:
//   bit 0       set = left hand
//   bit 4 (0x10) set = 5 sensors, clear = 14 sensors
//   bits 1-2    00 = wired, 01 (0x02) = wireless port A, 11 (0x06) = wireless port B
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/raw_frame.hpp"

namespace glovebridge::hal::inputs {

inline constexpr std::uint16_t k5dtVendorId = 0x5D70;
inline constexpr std::size_t kUsbReportSize = 64;
// Word index of thumb, index, middle, ring, little in a report.
inline constexpr int kUsbFingerWord[kFingers] = {0, 3, 6, 9, 12};

enum class UsbLink5dt { wired, wireless_port_a, wireless_port_b, unknown };

struct UsbGloveId {
  bool left_hand = false;
  int sensors = 5;  // 5 or 14
  UsbLink5dt link = UsbLink5dt::wired;
};

UsbGloveId decode_product_id(std::uint16_t product_id);
// The hand a product id names (bit 0): what hand= filters and checks compare.
inline core::Hand product_hand(std::uint16_t product_id) {
  return decode_product_id(product_id).left_hand ? core::Hand::left : core::Hand::right;
}
// "right hand, 5 sensors, wired" for logs.
std::string describe(const UsbGloveId& id);

enum class ReportStatus {
  ok,
  bad_length,  // not 64 bytes: dropped and counted by the caller
  clamped,     // ok, but some word held more than 12 bits and was clamped to 4095
};

// Decodes one input report into `out.counts` (t_us is left alone). On bad_length
// `out` is not touched.
ReportStatus decode_usb_report(std::span<const std::uint8_t> report, RawFrame& out);

}  // namespace glovebridge::hal::inputs
