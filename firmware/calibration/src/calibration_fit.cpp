#include "glovebridge/calibration/calibration_fit.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "glovebridge/files/atomic_file.hpp"
#include "glovebridge/hal/number_text.hpp"
#include "glovebridge/model/eq4_fit.hpp"

namespace glovebridge::calibration {

CalibrationResult fit_calibration(const std::vector<CalibrationPoint>& points, double min_span) {
  std::vector<model::Eq4Point> eq4;
  for (const auto& p : points) eq4.push_back({p.angle_deg, p.counts});
  const model::Eq4Fit fit = model::fit_eq4(eq4, min_span);
  CalibrationResult r;
  r.points = points;
  r.gain = fit.calibration.gain;
  r.offset = fit.calibration.offset;
  r.rms_deg = fit.residual_rms_deg;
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
  files::write_file_atomically(path, j.dump(2) + "\n");
}

void save_calibration_readings(const CalibrationResult& r, const std::string& path) {
  std::string csv = "# eq. 4 readings captured by the glovebridge calibration flow\n";
  csv += "mcp_deg,thumb,index,middle,ring,little\n";
  for (const auto& p : r.points) {
    hal::append_shortest(csv, p.angle_deg);
    for (double c : p.counts) {
      csv += ',';
      hal::append_fixed(csv, c, 3);
    }
    csv += "\n";
  }
  files::write_file_atomically(path, csv);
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

}  // namespace glovebridge::calibration
