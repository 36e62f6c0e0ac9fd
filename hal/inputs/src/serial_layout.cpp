#include "glovebridge/hal/inputs/serial_layout.hpp"

namespace glovebridge::hal::inputs {
namespace {

// What the wired and the wireless Data Glove 5 share (VRPN vrpn_5dt): 0x80,
// the five fingers in bytes 1..5, pitch, roll, a checksum over bytes 0..7 in
// byte 8 whose kind the framer detects; a left glove's fingers little first.
PacketLayout dg5_packet() {
  PacketLayout l;
  l.header = {0x80};
  l.value_bits = 8;
  l.value_width = 1;
  l.finger_offset = {1, 2, 3, 4, 5};
  l.checksum = Checksum::sum8;
  l.checksum_at = 8;
  l.checksum_from = 0;
  l.checksum_to = 8;
  l.detect_checksum = true;
  l.left_little_first = true;  // per the 5DT glove's description (issue 14); unverified
  return l;
}

std::vector<PacketLayout> make_table() {
  std::vector<PacketLayout> t;
  {
    // 0x80, thumb, index, middle, ring, little, pitch, roll, checksum [, 0x55]
    PacketLayout l = dg5_packet();
    l.model = "dg5";
    l.note = "5DT Data Glove 5 (wired), layout per VRPN vrpn_5dt; checksum kind/range unverified";
    l.baud = 19200;
    l.length = 9;
    l.pad_after = 0x55;
    l.command_protocol = true;
    t.push_back(l);
  }
  {
    // 0x80, five fingers, pitch, roll, checksum, capability (0x01 right / 0x40 left)
    PacketLayout l = dg5_packet();
    l.model = "dg5-wireless";
    l.note = "5DT Data Glove 5 wireless, 10-byte stream per VRPN vrpn_5dt; checksum unverified";
    l.baud = 9600;
    l.length = 10;
    l.check_at = 9;
    l.check_values = {0x01, 0x40};
    l.left_mark = 0x40;
    t.push_back(l);
  }
  {
    // '<' 'D', sixteen big-endian 16-bit sensor values, two trailing bytes
    // (VRPN ignores them). The near-knuckle sensors of the 14-sensor order
    // (0, 3, 6, 9, 12) stand for the fingers, as on the USB glove.
    PacketLayout l;
    l.model = "dg16";
    l.note =
        "5DT Data Glove 16, 36-byte '<D' packet per VRPN vrpn_5dt16; trailer and sensor order "
        "unverified";
    l.baud = 19200;
    l.header = {'<', 'D'};
    l.length = 36;
    l.value_bits = 12;
    l.value_width = 2;
    l.finger_offset = {2 + 0 * 2, 2 + 3 * 2, 2 + 6 * 2, 2 + 9 * 2, 2 + 12 * 2};
    l.checksum = Checksum::none;
    l.others.push_back({{'<', 'I'}, 7});  // info packet: '<' 'I' + 5 bytes (VRPN)
    t.push_back(l);
  }
  {
    // 5DT Data Glove 5 Ultra serial / wireless kit: 115200 8N1, layout not public.
    PacketLayout l;
    l.model = "dg5-ultra";
    l.note =
        "5DT Data Glove 5 Ultra serial: layout NOT public and NOT verified; give "
        "header=/length=/fields= in the board";
    l.baud = 115200;
    t.push_back(l);
  }
  return t;
}

}  // namespace

const std::vector<PacketLayout>& builtin_layouts() {
  static const std::vector<PacketLayout> table = make_table();
  return table;
}

const PacketLayout* find_layout(const std::string& model) {
  for (const auto& l : builtin_layouts())
    if (l.model == model) return &l;
  return nullptr;
}

std::string validate_layout(const PacketLayout& l) {
  if (l.header.empty()) return "no header bytes";
  if (l.length < l.header.size() + 1) return "length shorter than the header";
  if (l.length > 255) return "length above 255";
  if (l.value_width != 1 && l.value_width != 2) return "value width must be 1 or 2 bytes";
  if (l.value_bits < 1 || l.value_bits > 8 * l.value_width)
    return "value bits do not fit the field";
  for (std::size_t off : l.finger_offset)
    // Written so that no sum wraps, whatever offset a caller gives.
    if (off >= l.length || l.length - off < static_cast<std::size_t>(l.value_width))
      return "a finger field lies outside the packet";
  if (l.checksum != Checksum::none) {
    if (l.checksum_at >= l.length) return "checksum byte outside the packet";
    if (l.checksum_from >= l.checksum_to || l.checksum_to > l.length) return "bad checksum range";
    if (l.checksum_at >= l.checksum_from && l.checksum_at < l.checksum_to)
      return "the checksum covers its own byte";
  }
  if (l.check_at && (*l.check_at >= l.length || l.check_values.empty())) return "bad check byte";
  for (const auto& o : l.others)  // skipped whole: an empty one would never move on
    if (o.header.empty() || o.length < o.header.size()) return "bad other-packet entry";
  return "";
}

std::uint8_t compute_checksum(Checksum kind, const std::uint8_t* p, std::size_t from,
                              std::size_t to) {
  std::uint8_t c = 0;
  for (std::size_t i = from; i < to; ++i) {
    if (kind == Checksum::xor8) c = static_cast<std::uint8_t>(c ^ p[i]);
    if (kind == Checksum::sum8) c = static_cast<std::uint8_t>(c + p[i]);
  }
  return c;
}

}  // namespace glovebridge::hal::inputs
