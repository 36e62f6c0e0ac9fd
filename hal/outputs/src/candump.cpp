#include "glovebridge/hal/outputs/candump.hpp"

#include <array>
#include <cstdio>
#include <cstring>

#include "glovebridge/hal/number_text.hpp"

namespace glovebridge::hal::outputs {
namespace {

bool fail(std::string& error, std::size_t column, const std::string& why) {
  error = "column " + std::to_string(column + 1) + ": " + why;
  return false;
}

// "(" and the seconds: ten digits (zero-padded), more for a time past them
// (sec < 2^64 / 10^6, at most 14 digits), written right to left from the end
// the count gives.
char* write_seconds(char* out, std::uint64_t sec) {
  *out++ = '(';
  int sec_digits = 10;
  for (std::uint64_t limit = 10'000'000'000ull; sec >= limit; limit *= 10) ++sec_digits;
  put_digits_before(out + sec_digits, sec, sec_digits);
  return out + sec_digits;
}

constexpr char kHex[] = "0123456789ABCDEF";
// "00" to "FF": a byte's two hex digits in one two-byte copy.
constexpr auto kHexPairs = [] {
  std::array<char, 512> t{};
  for (int b = 0; b < 256; ++b) {
    t[static_cast<std::size_t>(2 * b)] = kHex[b >> 4];
    t[static_cast<std::size_t>(2 * b + 1)] = kHex[b & 0xF];
  }
  return t;
}();

// "ID#" or "ID##B", then two hex digits a byte (at most 64 bytes).
char* write_id_and_data(char* out, const CanFrame& frame) {
  // Three hex digits of a standard id, eight of an extended one.
  const auto pair = [&](std::uint32_t byte) {
    std::memcpy(out, &kHexPairs[2 * std::size_t{byte}], 2);
    out += 2;
  };
  if (frame.extended) {
    const std::uint32_t id = frame.id & 0x1FFFFFFFu;
    for (int shift = 24; shift >= 0; shift -= 8) pair((id >> shift) & 0xFFu);
  } else {
    const std::uint32_t id = frame.id & 0x7FFu;
    *out++ = kHex[id >> 8];
    pair(id & 0xFFu);
  }
  *out++ = '#';
  if (frame.fd) {
    *out++ = '#';
    *out++ = kHex[frame.brs ? 1 : 0];  // CANFD_BRS = 0x01
  }
  const int len = frame.len > 64 ? 64 : frame.len;
  for (int i = 0; i < len; ++i, out += 2)
    std::memcpy(out, &kHexPairs[2 * std::size_t{frame.data[static_cast<std::size_t>(i)]}], 2);
  return out;
}

// The rest of the line after the seconds: ".%06u) IFACE ", then the id and data.
char* write_after_seconds(char* out, std::uint32_t usec, std::string_view iface,
                          const CanFrame& frame) {
  *out++ = '.';
  put_digits_before(out + 6, usec, 6);
  out += 6;
  *out++ = ')';
  *out++ = ' ';
  std::memcpy(out, iface.data(), iface.size());
  out += iface.size();
  *out++ = ' ';
  return write_id_and_data(out, frame);
}

}  // namespace

char* write_candump(char* out, std::uint64_t t_us, std::string_view iface, const CanFrame& frame) {
  // Written straight into the caller's buffer: snprintf was most of the CAN
  // log's cost per frame, and then a string append per piece most of what was
  // left (docs/PERFORMANCE.md, the whole frame).
  out = write_seconds(out, t_us / 1000000);
  return write_after_seconds(out, static_cast<std::uint32_t>(t_us % 1000000), iface, frame);
}

CandumpLineWriter::CandumpLineWriter(std::string_view iface) : iface_(iface) {
  if (iface.size() + 3 <= sizeof iface_text_) {
    iface_text_[0] = ')';
    iface_text_[1] = ' ';
    std::memcpy(iface_text_ + 2, iface.data(), iface.size());
    iface_text_[2 + iface.size()] = ' ';
  }
}

char* CandumpLineWriter::write(char* out, std::uint64_t t_us, const CanFrame& frame) {
  const std::uint64_t sec = t_us / 1000000;
  if (sec != sec_) {
    sec_size_ = static_cast<std::size_t>(write_seconds(sec_text_, sec) - sec_text_);
    sec_ = sec;
  }
  // Whole buffers in fixed-size copies (the line's room is larger), of which
  // the first characters count.
  static_assert(sizeof sec_text_ + 7 + sizeof iface_text_ < candump_room(0));
  std::memcpy(out, sec_text_, sizeof sec_text_);
  out += sec_size_;
  if (iface_.size() + 3 > sizeof iface_text_)  // a long name: the general way
    return write_after_seconds(out, static_cast<std::uint32_t>(t_us % 1000000), iface_, frame);
  *out++ = '.';
  put_digits_before(out + 6, t_us % 1000000, 6);
  out += 6;
  std::memcpy(out, iface_text_, sizeof iface_text_);
  return write_id_and_data(out + iface_.size() + 3, frame);
}

void append_candump(std::string& s, std::uint64_t t_us, std::string_view iface,
                    const CanFrame& frame) {
  const std::size_t at = s.size();
  s.resize(at + candump_room(iface.size()));
  char* const end = write_candump(s.data() + at, t_us, iface, frame);
  s.resize(static_cast<std::size_t>(end - s.data()));
}

std::string format_candump(const CandumpRecord& r) {
  std::string s;
  append_candump(s, r.t_us, r.iface, r.frame);
  return s;
}

bool parse_candump(std::string_view line, CandumpRecord& out, std::string& error) {
  out = CandumpRecord{};
  std::size_t i = 0;
  if (line.empty() || line[0] != '(') return fail(error, 0, "expected '(' starting the timestamp");
  ++i;
  std::uint64_t sec = 0, usec = 0;
  std::size_t digits = 0;
  while (i < line.size() && line[i] >= '0' && line[i] <= '9') {
    sec = sec * 10 + static_cast<std::uint64_t>(line[i++] - '0');
    ++digits;
  }
  if (digits == 0 || i >= line.size() || line[i] != '.') {
    return fail(error, i, "expected seconds.microseconds");
  }
  ++i;
  digits = 0;
  while (i < line.size() && line[i] >= '0' && line[i] <= '9') {
    usec = usec * 10 + static_cast<std::uint64_t>(line[i++] - '0');
    ++digits;
  }
  if (digits != 6) return fail(error, i, "expected 6 digits of microseconds");
  if (i >= line.size() || line[i] != ')') return fail(error, i, "expected ')'");
  ++i;
  out.t_us = sec * 1000000 + usec;
  if (i >= line.size() || line[i] != ' ') return fail(error, i, "expected a space");
  ++i;
  const std::size_t iface_at = i;
  while (i < line.size() && line[i] != ' ') ++i;
  if (i == iface_at || i >= line.size()) return fail(error, iface_at, "expected an interface name");
  out.iface = std::string(line.substr(iface_at, i - iface_at));
  ++i;
  const std::size_t id_at = i;
  std::uint32_t id = 0;
  while (i < line.size() && line[i] != '#') {
    const int v = hex_digit(line[i]);
    if (v < 0) return fail(error, i, "bad hex digit in the identifier");
    id = (id << 4) | static_cast<std::uint32_t>(v);
    ++i;
  }
  const std::size_t id_len = i - id_at;
  if (i >= line.size()) return fail(error, i, "expected '#'");
  if (id_len == 3) {
    if (id > 0x7FF) return fail(error, id_at, "11-bit identifier above 0x7FF");
  } else if (id_len == 8) {
    if (id > 0x1FFFFFFF) return fail(error, id_at, "29-bit identifier above 0x1FFFFFFF");
    out.frame.extended = true;
  } else {
    return fail(error, id_at, "identifier must have 3 or 8 hex digits");
  }
  out.frame.id = id;
  ++i;  // '#'
  std::size_t max_len = 8;
  if (i < line.size() && line[i] == '#') {
    ++i;
    if (i >= line.size()) return fail(error, i, "expected the CAN FD flags nibble");
    const int flags = hex_digit(line[i]);
    if (flags < 0) return fail(error, i, "bad CAN FD flags nibble");
    out.frame.fd = true;
    out.frame.brs = (flags & 0x1) != 0;
    max_len = 64;
    ++i;
  } else if (i < line.size() && (line[i] == 'R' || line[i] == 'r')) {
    return fail(error, i, "remote frames are not supported");
  }
  std::size_t n = 0;
  while (i < line.size()) {
    if (line[i] == '.') {  // candump allows '.' between bytes
      ++i;
      continue;
    }
    if (i + 1 >= line.size()) return fail(error, i, "odd number of data hex digits");
    const int hi = hex_digit(line[i]), lo = hex_digit(line[i + 1]);
    if (hi < 0 || lo < 0) return fail(error, hi < 0 ? i : i + 1, "bad hex digit in the data");
    if (n >= max_len) return fail(error, i, "more than " + std::to_string(max_len) + " data bytes");
    out.frame.data[n++] = static_cast<std::uint8_t>((hi << 4) | lo);
    i += 2;
  }
  if (out.frame.fd && !valid_fd_length(static_cast<int>(n))) {
    return fail(error, i, std::to_string(n) + " is not a valid CAN FD length");
  }
  out.frame.len = static_cast<std::uint8_t>(n);
  return true;
}

}  // namespace glovebridge::hal::outputs
