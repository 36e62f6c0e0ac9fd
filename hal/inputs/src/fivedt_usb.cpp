#include "glovebridge/hal/inputs/fivedt_usb.hpp"

namespace glovebridge::hal::inputs {

namespace {

// The link field of the product id (bits 1-2) and each link's name; a field
// not listed (2) is UsbLink5dt::unknown. VRPN tests the port A mask first,
// which also matches port B (0x06 & 0x02); we compare the field as a whole.
struct LinkRow {
  unsigned field;
  UsbLink5dt link;
  const char* name;
};
constexpr LinkRow kLinks[] = {{0, UsbLink5dt::wired, "wired"},
                              {1, UsbLink5dt::wireless_port_a, "wireless port A"},
                              {3, UsbLink5dt::wireless_port_b, "wireless port B"}};

}  // namespace

UsbGloveId decode_product_id(std::uint16_t pid) {
  UsbGloveId id;
  id.left_hand = (pid & 0x0001) != 0;
  id.sensors = (pid & 0x0010) != 0 ? 5 : 14;
  id.link = UsbLink5dt::unknown;
  for (const auto& row : kLinks)
    if (row.field == ((pid >> 1) & 0x3u)) id.link = row.link;
  return id;
}

std::string describe(const UsbGloveId& id) {
  std::string s = id.left_hand ? "left hand, " : "right hand, ";
  s += std::to_string(id.sensors) + " sensors, ";
  const char* link = "unknown link";
  for (const auto& row : kLinks)
    if (row.link == id.link) link = row.name;
  return s + link;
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
