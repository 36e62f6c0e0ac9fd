#pragma once
// Packet layouts of the 5DT serial gloves, as data. The framer (serial_framer.hpp)
// reads only this table, so a newly verified layout is a new table row or a few
// keys in a board file (see docs/INPUTS.md), not new parsing code.
//
// Provenance (docs/INPUTS.md has the details):
//   dg5, dg5-wireless, dg16: byte layouts from VRPN's vrpn_5dt / vrpn_5dt16 drivers.
//     VRPN does not check the checksums; which bytes the checksum covers and
//     whether it is XOR or an 8-bit sum is NOT verified against a glove.
//   dg5-ultra (serial / wireless kit, 115200 8N1): the layout is not public.
//     The row holds only the line settings; a board must give the layout keys.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glovebridge/hal/raw_frame.hpp"

namespace glovebridge::hal::inputs {

enum class Checksum { none, xor8, sum8 };

struct PacketLayout {
  std::string model;
  std::string note;       // provenance, one line
  bool verified = false;  // true only when checked against a real glove
  int baud = 19200;
  std::vector<std::uint8_t> header;                   // bytes a packet starts with
  std::size_t length = 0;                             // whole packet, header included
  int value_bits = 8;                                 // resolution of one sensor field
  int value_width = 1;                                // bytes per sensor field (2 = big-endian)
  std::array<std::size_t, kFingers> finger_offset{};  // byte offset of thumb..little
  Checksum checksum = Checksum::none;
  // The public descriptions of the DG5 checksum disagree (an 8-bit sum or XOR,
  // with or without the header byte): when the board does not fix it
  // (checksum=, checksum_range=), the framer picks the variant the first
  // packets match (serial_framer.hpp). Off for a board-fixed checksum.
  bool detect_checksum = false;
  std::size_t checksum_at = 0;    // byte holding the checksum
  std::size_t checksum_from = 0;  // checksum covers bytes [from, to)
  std::size_t checksum_to = 0;
  // Byte that must hold one of `check_values` (e.g. the wireless capability byte).
  std::optional<std::size_t> check_at;
  std::vector<std::uint8_t> check_values;
  // A single byte some units send after each packet (the DG5's 0x55), skipped
  // silently instead of being counted as noise.
  std::optional<std::uint8_t> pad_after;
  // Other packets the glove may interleave (the DG16's 7-byte "<I" info packet):
  // skipped whole and counted, not treated as noise.
  struct Other {
    std::vector<std::uint8_t> header;
    std::size_t length = 0;
  };
  std::vector<Other> others;
  // The wired DG5 protocol: reset with 'A' (answer 'U'), read the 'G' info block,
  // then 'D' to stream (or 'C' per packet).
  bool command_protocol = false;
  // A left glove of this model sends its fingers little first: the framer puts
  // them back thumb first when the glove is a left one. Which glove it is: the
  // `left_mark` value in the `check_at` byte of each packet (the wireless DG5's
  // capability byte), else the info block of the handshake (the wired DG5),
  // else the board's hand=. A board can say otherwise (left_order=).
  bool left_little_first = false;
  std::optional<std::uint8_t> left_mark;
  bool complete() const { return !header.empty() && length > 0; }
};

// The built-in rows: "dg5", "dg5-wireless", "dg16", "dg5-ultra".
const std::vector<PacketLayout>& builtin_layouts();
const PacketLayout* find_layout(const std::string& model);

// Checks the layout is self-consistent (fields and checksum inside the packet...);
// returns "" when fine, else what is wrong.
std::string validate_layout(const PacketLayout& layout);

// The checksum of bytes [from, to) of `packet`.
std::uint8_t compute_checksum(Checksum kind, const std::uint8_t* packet, std::size_t from,
                              std::size_t to);

}  // namespace glovebridge::hal::inputs
