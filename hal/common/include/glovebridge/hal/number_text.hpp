#pragma once
// Numbers as text for every line format the project writes (the bridge's JSON
// lines and web view, glovectl's JSON and text prints, joint CSV and BVH
// recordings): one formatter, so every output rounds and spells a number the
// same way; and the hex digit reader of the line formats the project reads.
#include <string>

namespace glovebridge::hal {

// v with `decimals` digits after the point, right-aligned in `width`
// characters (0: no padding): printf's "%*.*f" in the C locale. NaN or infinity
// is written as 0 (JSON and CSV have no such number; no producer makes one).
void append_fixed(std::string& s, double v, int decimals, int width = 0);

// The shortest text that reads back as exactly v ("0", "22.5", "1e+20"): for a
// value a person typed (a calibration angle), kept as given. NaN or infinity is
// written as 0, as above.
void append_shortest(std::string& s, double v);

// v as "0x" and at least `digits` lowercase hex digits, as lsusb and the
// board files spell USB ids ("0x5d70").
void append_hex(std::string& s, unsigned long long v, int digits = 4);

// v in decimal, no padding (sequence numbers, counts, status bits).
void append_unsigned(std::string& s, unsigned long long v);

// For lines built in the caller's own buffer (the bridge's JSON lines): the
// same characters as append_fixed / append_unsigned without padding, written at
// `out`, which must have room for kNumberRoom characters; returns the end.
inline constexpr int kNumberRoom = 64;
char* write_fixed(char* out, double v, int decimals);
char* write_unsigned(char* out, unsigned long long v);

// For a line built right to left in the caller's own buffer (the candump
// timestamp): writes v's decimal digits so that they end just before `end`, at
// least `min_digits` of them (zero-padded on the left, at most 20 without it),
// and returns where they start.
char* put_digits_before(char* end, unsigned long long v, int min_digits = 1);

// And back: the value of one hex digit (0-9, a-f, A-F), -1 for any other
// character (the candump log's ids and data, recorded USB reports).
constexpr int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace glovebridge::hal
