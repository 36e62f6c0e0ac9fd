#pragma once
// candump log lines, the format `candump -l` / `candump -L` write and
// `canplayer` / `log2asc` read:
//   (1436509052.249713) vcan0 123#11223344          classic, 11-bit id (3 hex digits)
//   (1436509052.249713) vcan0 12345678#1122         classic, 29-bit id (8 hex digits)
//   (1436509052.249713) vcan0 123##1112233          CAN FD: '##', flags nibble, data
// (can-utils lib.c, sprint_canframe / parse_canframe).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "glovebridge/hal/outputs/can_frame.hpp"

namespace glovebridge::hal::outputs {

struct CandumpRecord {
  std::uint64_t t_us = 0;
  std::string iface;
  CanFrame frame;
};

std::string format_candump(const CandumpRecord& record);
// The same line at the end of `out`: a log port reuses one buffer, so a frame
// allocates nothing once it is large enough.
void append_candump(std::string& out, std::uint64_t t_us, std::string_view iface,
                    const CanFrame& frame);
// The same written at `out`, which has room for candump_room(iface.size())
// characters; returns the end. The log port's way: no string, no allocation.
constexpr std::size_t candump_room(std::size_t iface_size) {
  return 1 + 20 + 1 + 6 + 2 + iface_size + 1 + 8 + 3 + 2 * 64;
}
char* write_candump(char* out, std::uint64_t t_us, std::string_view iface, const CanFrame& frame);

// write_candump for a log of one interface, line after line: the seconds'
// ten digits change once a second, so they are written once and copied until
// they change, and ") IFACE " is written once (the same characters as
// write_candump; a pose's eight lines cost about 1,000 instructions less).
class CandumpLineWriter {
 public:
  explicit CandumpLineWriter(std::string_view iface);
  // `out` has room for candump_room(iface.size()) characters; returns the end.
  char* write(char* out, std::uint64_t t_us, const CanFrame& frame);

 private:
  std::uint64_t sec_ = UINT64_MAX;  // the seconds sec_text_ holds
  char sec_text_[1 + 20 + 1] = {};  // "(" and the seconds' digits
  std::size_t sec_size_ = 0;
  char iface_text_[24] = {};  // ") IFACE ", copied whole when it fits
  std::string iface_;
};

// Parses one line (without its newline). On failure returns false and sets
// `error` to "column N: problem". Remote frames ("R") are refused: glovebridge
// never sends them.
bool parse_candump(std::string_view line, CandumpRecord& out, std::string& error);

}  // namespace glovebridge::hal::outputs
