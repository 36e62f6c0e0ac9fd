#pragma once
// A recording of raw USB input reports, as text so it can be read, diffed and
// hand-edited to make a bad case:
//
//   # glovebridge usb-reports v1          (comments and blank lines are ignored)
//   <t_us> <hex bytes>                    one report per line, any length
//
// `glovectl capture --raw` writes it from a live glove; the simulator generates
// it (sim/glove_emulators); the 5dt-usb-replay source plays it back through the
// same decoder as the live glove.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace glovebridge::hal::inputs {

struct RecordedReport {
  std::uint64_t t_us = 0;
  std::vector<std::uint8_t> bytes;
};

// Throws std::runtime_error "file:line: why" on a malformed line or unreadable file.
std::vector<RecordedReport> read_report_file(const std::string& path);
std::vector<RecordedReport> parse_reports(std::istream& in, const std::string& name);

void write_report_header(std::ostream& out);
void write_report_line(std::ostream& out, std::uint64_t t_us, const std::uint8_t* bytes,
                       std::size_t n);

}  // namespace glovebridge::hal::inputs
