#include "glovebridge/fitting/calibration.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "glovebridge/files/number_parse.hpp"
#include "glovebridge/model/eq4_fit.hpp"

namespace glovebridge::fitting {
namespace {

struct Field {
  std::string text;
  int column;  // 1-based character column where the field starts
};

std::vector<Field> split(const std::string& line) {
  std::vector<Field> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    const auto end = comma == std::string::npos ? line.size() : comma;
    std::string text = line.substr(start, end - start);
    int column = static_cast<int>(start) + 1;
    const auto b = text.find_first_not_of(" \t");
    const auto e = text.find_last_not_of(" \t");
    if (b == std::string::npos) {
      text.clear();
    } else {
      column += static_cast<int>(b);
      text = text.substr(b, e - b + 1);
    }
    out.push_back({text, column});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

[[noreturn]] void fail(const std::string& path, int line, int column, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                           what);
}

}  // namespace

std::vector<CalibrationReading> read_calibration_readings(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  const auto& kNames = model::kFingerNames;
  std::string line;
  int number = 0;
  int angle_col = -1;
  std::array<int, model::kFingers> finger_col{};
  finger_col.fill(-1);
  std::size_t header_fields = 0;
  std::vector<CalibrationReading> out;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos ||
        line[line.find_first_not_of(" \t")] == '#')
      continue;
    const std::vector<Field> fields = split(line);
    if (angle_col < 0) {  // the header
      header_fields = fields.size();
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].text == "mcp_deg") angle_col = static_cast<int>(i);
        for (int f = 0; f < model::kFingers; ++f)
          if (fields[i].text == kNames[f])
            finger_col[static_cast<std::size_t>(f)] = static_cast<int>(i);
      }
      if (angle_col < 0) fail(path, number, 1, "header has no `mcp_deg` column");
      for (int f = 0; f < model::kFingers; ++f)
        if (finger_col[static_cast<std::size_t>(f)] < 0)
          fail(path, number, 1, std::string("header has no `") + kNames[f] + "` column");
      continue;
    }
    if (fields.size() != header_fields)
      fail(path, number, fields.back().column,
           std::to_string(fields.size()) + " fields, the header has " +
               std::to_string(header_fields));
    auto number_at = [&](int col, const char* name) {
      const Field& fd = fields[static_cast<std::size_t>(col)];
      const std::optional<double> v = files::parse_finite(fd.text);
      if (!v)
        fail(path, number, fd.column,
             "column `" + std::string(name) + "`: '" + fd.text + "' is not a number");
      return *v;
    };
    CalibrationReading r;
    r.line = number;
    r.mcp_deg = number_at(angle_col, "mcp_deg");
    for (int f = 0; f < model::kFingers; ++f)
      r.counts[static_cast<std::size_t>(f)] =
          number_at(finger_col[static_cast<std::size_t>(f)], kNames[f]);
    out.push_back(r);
  }
  if (angle_col < 0) throw std::runtime_error(path + ":1:1: empty file, expected a header row");
  if (out.empty()) fail(path, number + 1, 1, "no readings after the header");
  return out;
}

CalibrationFit fit_calibration(const std::vector<CalibrationReading>& readings) {
  std::vector<model::Eq4Point> points;
  for (const auto& r : readings) points.push_back({r.mcp_deg, r.counts});
  const model::Eq4Fit eq4 = model::fit_eq4(points);
  CalibrationFit fit;
  fit.calibration = eq4.calibration;
  fit.residual_rms_deg = eq4.residual_rms_deg;
  fit.angles = eq4.angles;
  return fit;
}

}  // namespace glovebridge::fitting
