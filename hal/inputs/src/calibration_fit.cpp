#include "glovebridge/hal/inputs/calibration_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "glovebridge/hal/inputs/atomic_file.hpp"

namespace glovebridge::hal::inputs {
namespace {

const char* const kNames[kFingers] = {"thumb", "index", "middle", "ring", "little"};

}  // namespace

CalibrationResult fit_calibration(const std::vector<CalibrationPoint>& points, double min_span) {
  std::set<double> angles;
  for (const auto& p : points) angles.insert(p.angle_deg);
  if (angles.size() < 2)
    throw std::invalid_argument("calibration needs readings at two or more different angles");
  CalibrationResult r;
  r.points = points;
  const double n = static_cast<double>(points.size());
  for (int f = 0; f < kFingers; ++f) {
    const auto i = static_cast<std::size_t>(f);
    double mc = 0, ma = 0, lo = 1e300, hi = -1e300;
    for (const auto& p : points) {
      mc += p.counts[i];
      ma += p.angle_deg;
      lo = std::min(lo, p.counts[i]);
      hi = std::max(hi, p.counts[i]);
    }
    mc /= n;
    ma /= n;
    if (hi - lo < min_span)
      throw std::invalid_argument(std::string(kNames[f]) + ": the sensor moved only " +
                                  std::to_string(static_cast<int>(hi - lo)) +
                                  " counts over the poses; is it connected and on the finger?");
    // Least squares of angle on counts (the angle is what we set, the count what we read).
    double sxy = 0, sxx = 0;
    for (const auto& p : points) {
      sxy += (p.counts[i] - mc) * (p.angle_deg - ma);
      sxx += (p.counts[i] - mc) * (p.counts[i] - mc);
    }
    r.gain[i] = sxy / sxx;
    r.offset[i] = ma - r.gain[i] * mc;
    double ss = 0;
    for (const auto& p : points) {
      const double e = r.gain[i] * p.counts[i] + r.offset[i] - p.angle_deg;
      ss += e * e;
    }
    r.rms_deg[i] = std::sqrt(ss / n);
  }
  return r;
}

void save_calibration(const CalibrationResult& r, const std::string& path) {
  nlohmann::json j;
  j["format"] = "glovebridge-calibration";
  j["version"] = 1;
  j["equation"] = "S = gain * counts + offset (METHOD.md eq. 4), per finger thumb..little";
  j["gain"] = r.gain;
  j["offset"] = r.offset;
  j["rms_deg"] = r.rms_deg;
  j["points"] = nlohmann::json::array();
  for (const auto& p : r.points)
    j["points"].push_back({{"angle_deg", p.angle_deg}, {"counts", p.counts}});
  if (r.has_grip) j["grip_counts"] = r.grip;
  write_file_atomically(path, j.dump(2) + "\n");
}

void save_calibration_readings(const CalibrationResult& r, const std::string& path) {
  std::string csv = "# eq. 4 readings captured by the glovebridge calibration flow\n";
  csv += "mcp_deg,thumb,index,middle,ring,little\n";
  char buf[64];
  for (const auto& p : r.points) {
    std::snprintf(buf, sizeof buf, "%g", p.angle_deg);
    csv += buf;
    for (double c : p.counts) {
      std::snprintf(buf, sizeof buf, ",%.3f", c);
      csv += buf;
    }
    csv += "\n";
  }
  write_file_atomically(path, csv);
}

CalibrationResult load_calibration(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open calibration file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(f);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (j.value("format", "") != "glovebridge-calibration" || j.value("version", 0) != 1)
    throw std::runtime_error(path + ": not a glovebridge-calibration v1 file");
  CalibrationResult r;
  try {
    r.gain = j.at("gain").get<std::array<double, kFingers>>();
    r.offset = j.at("offset").get<std::array<double, kFingers>>();
    if (j.contains("rms_deg")) r.rms_deg = j["rms_deg"].get<std::array<double, kFingers>>();
    for (const auto& p : j.value("points", nlohmann::json::array()))
      r.points.push_back(
          {p.at("angle_deg").get<double>(), p.at("counts").get<std::array<double, kFingers>>()});
    if (j.contains("grip_counts")) {
      r.grip = j["grip_counts"].get<std::array<double, kFingers>>();
      r.has_grip = true;
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return r;
}

}  // namespace glovebridge::hal::inputs
