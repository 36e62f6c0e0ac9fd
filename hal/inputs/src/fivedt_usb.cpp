#include "glovebridge/hal/inputs/fivedt_usb.hpp"

namespace glovebridge::hal::inputs {

UsbGloveId decode_product_id(std::uint16_t pid) {
  UsbGloveId id;
  id.left_hand = (pid & 0x0001) != 0;
  id.sensors = (pid & 0x0010) != 0 ? 5 : 14;
  // Bits 1-2 name the link. VRPN tests the port A mask first, which also matches
  // port B (0x06 & 0x02); we compare the two-bit field as a whole instead.
  switch ((pid >> 1) & 0x3) {
    case 0:
      id.link = UsbLink5dt::wired;
      break;
    case 1:
      id.link = UsbLink5dt::wireless_port_a;
      break;
    case 3:
      id.link = UsbLink5dt::wireless_port_b;
      break;
    default:
      id.link = UsbLink5dt::unknown;
      break;
  }
  return id;
}

std::string describe(const UsbGloveId& id) {
  std::string s = id.left_hand ? "left hand, " : "right hand, ";
  s += std::to_string(id.sensors) + " sensors, ";
  switch (id.link) {
    case UsbLink5dt::wired:
      s += "wired";
      break;
    case UsbLink5dt::wireless_port_a:
      s += "wireless port A";
      break;
    case UsbLink5dt::wireless_port_b:
      s += "wireless port B";
      break;
    case UsbLink5dt::unknown:
      s += "unknown link";
      break;
  }
  return s;
}

ReportStatus decode_usb_report(std::span<const std::uint8_t> report, RawFrame& out) {
  if (report.size() != kUsbReportSize) return ReportStatus::bad_length;
  bool clamped = false;
  for (int f = 0; f < kFingers; ++f) {
    const std::size_t at = static_cast<std::size_t>(kUsbFingerWord[f]) * 2;
    unsigned word = (unsigned{report[at]} << 8) | report[at + 1];
    if (word > kMaxCount) {
      // The words are 12-bit; anything above is not a reading we can trust, but
      // the rest of the report is still good, so saturate rather than drop.
      word = kMaxCount;
      clamped = true;
    }
    out.counts[static_cast<std::size_t>(f)] = static_cast<std::uint16_t>(word);
  }
  return clamped ? ReportStatus::clamped : ReportStatus::ok;
}

}  // namespace glovebridge::hal::inputs
