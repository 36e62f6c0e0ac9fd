#include "glovebridge/hal/inputs/usb_report_file.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "glovebridge/hal/number_text.hpp"

namespace glovebridge::hal::inputs {

std::vector<RecordedReport> parse_reports(std::istream& in, const std::string& name) {
  std::vector<RecordedReport> out;
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
    std::istringstream ls(line);
    std::string t, hex, extra;
    if (!(ls >> t)) continue;
    auto fail = [&](const std::string& why) {
      throw std::runtime_error(name + ":" + std::to_string(no) + ": " + why);
    };
    RecordedReport r;
    std::size_t used = 0;
    try {
      r.t_us = std::stoull(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t.size() || t[0] == '-')
      fail("time '" + t + "' is not a whole number of microseconds");
    if (!out.empty() && r.t_us < out.back().t_us) fail("time goes backwards");
    ls >> hex;
    if (ls >> extra) fail("unexpected '" + extra + "' after the report bytes");
    if (hex.size() % 2 != 0) fail("odd number of hex digits");
    for (std::size_t i = 0; i < hex.size(); i += 2) {
      int hi = hex_digit(hex[i]), lo = hex_digit(hex[i + 1]);
      if (hi < 0 || lo < 0) {
        const std::size_t col = line.find(hex, t.size()) + i + (hi < 0 ? 0 : 1) + 1;
        fail("bad hex digit at column " + std::to_string(col));
      }
      r.bytes.push_back(static_cast<std::uint8_t>(hi * 16 + lo));
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<RecordedReport> read_report_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open report file");
  return parse_reports(f, path);
}

void write_report_header(std::ostream& out) { out << "# glovebridge usb-reports v1\n"; }

void write_report_line(std::ostream& out, std::uint64_t t_us, const std::uint8_t* b,
                       std::size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string s = std::to_string(t_us);
  s += ' ';
  for (std::size_t i = 0; i < n; ++i) {
    s += digits[b[i] >> 4];
    s += digits[b[i] & 15];
  }
  s += '\n';
  out << s;
}

}  // namespace glovebridge::hal::inputs
