#include "glovebridge/fitting/sensor_recording.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "glovebridge/model/user_motions.hpp"

namespace glovebridge::fitting {

SensorRecording sensor_recording(const TrialData& trial) {
  SensorRecording r;
  r.motion = trial.motion;
  r.origin = trial.origin;
  r.t = trial.t;
  r.s.reserve(trial.joints.size());
  for (const Joints& j : trial.joints) r.s.push_back(sensors_of(j));
  return r;
}

std::vector<SensorRecording> sensor_recordings(const std::vector<TrialData>& trials) {
  std::vector<SensorRecording> out;
  out.reserve(trials.size());
  for (const TrialData& t : trials) out.push_back(sensor_recording(t));
  return out;
}

std::vector<Sensors> average_sensor_trajectory(const std::vector<const SensorRecording*>& recs,
                                               int points) {
  if (recs.empty()) throw std::invalid_argument("average trajectory: no recordings");
  if (points < 2) throw std::invalid_argument("average trajectory: at least 2 points");
  std::vector<Sensors> mean(static_cast<std::size_t>(points), Sensors{});
  for (const SensorRecording* r : recs) {
    if (r->s.size() < 2 || r->t.size() != r->s.size())
      throw std::invalid_argument(r->origin + ": a recording needs at least 2 rows");
    // The board's own calibration resamples a capture the same way
    // (model::with_user_motions): one capture gives the same trajectory.
    const std::vector<Sensors> one = model::resample_by_time(r->t, r->s, points);
    for (std::size_t k = 0; k < one.size(); ++k)
      for (std::size_t f = 0; f < one[k].size(); ++f)
        mean[k][f] += one[k][f] / static_cast<double>(recs.size());
  }
  return mean;
}

SensorRecording read_capture(const std::string& path, const std::string& motion,
                             const model::Calibration& cal) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return parse_capture(in, path, motion, cal);
}

SensorRecording parse_capture(std::istream& in, const std::string& path, const std::string& motion,
                              const model::Calibration& cal) {
  SensorRecording r;
  r.motion = motion;
  r.origin = path;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) throw std::runtime_error(where + "not a JSON object");
    // json::value() throws its own type_error (not a runtime_error) when "event"
    // is there but not a string: checked first, so the error names the line.
    const auto e = j.find("event");
    if (e != j.end() && !e->is_string())
      throw std::runtime_error(where + "\"event\" is not a string");
    if (e == j.end() || *e != "frame") continue;  // start, lost, end: not readings
    const auto c = j.find("counts");
    const auto t = j.find("t_us");
    if (c == j.end() || !c->is_array() || c->size() != model::kFingers)
      throw std::runtime_error(where + "a frame needs \"counts\": 5 numbers, thumb..little");
    if (t == j.end() || !t->is_number()) throw std::runtime_error(where + "a frame needs \"t_us\"");
    std::array<std::uint16_t, model::kFingers> counts{};
    for (int f = 0; f < model::kFingers; ++f) {
      const auto& v = (*c)[static_cast<std::size_t>(f)];
      if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 65535)
        throw std::runtime_error(where + "count " + std::to_string(f + 1) +
                                 " is not a whole number 0..65535");
      counts[static_cast<std::size_t>(f)] = static_cast<std::uint16_t>(v.get<long long>());
    }
    // Eq. 4, as the core does it (counts above 4095 held there), and as the
    // board's own calibration does it (model::with_user_motions).
    const Sensors s = model::sensors_from_counts(cal, counts);
    const double t_s = t->get<double>() * 1e-6;
    if (!r.t.empty() && t_s < r.t.back()) throw std::runtime_error(where + "time goes backwards");
    r.t.push_back(t_s);
    r.s.push_back(s);
  }
  if (r.s.size() < 2) throw std::runtime_error(path + ": fewer than 2 frames");
  return r;
}

}  // namespace glovebridge::fitting
