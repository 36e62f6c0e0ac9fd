#include "glovebridge/fitting/dataset.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "glovebridge/fitting/bvh.hpp"
#include "glovebridge/sim/joint_csv.hpp"
#include "glovebridge/sim/sensor_model.hpp"

namespace glovebridge::fitting {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

// "S3_harness_tied.csv" -> "harness_tied": the object, when files are by object.
std::string label_from_file(const std::string& path, const std::string& subject) {
  std::string stem = std::filesystem::path(path).stem().string();
  if (!subject.empty() && stem.rfind(subject + "_", 0) == 0) stem = stem.substr(subject.size() + 1);
  return stem;
}

// The line of a trial's row-th row: the reader skips blank lines, so count
// the file's non-blank lines from the trial's first. Only an error needs it.
int line_of_row(const std::string& path, int first_line, std::size_t row) {
  std::ifstream in(path);
  std::string text;
  int line = 0;
  std::size_t seen = 0;
  while (std::getline(in, text)) {
    if (++line < first_line || trim(text).empty()) continue;
    if (seen++ == row) return line;
  }
  return first_line;
}

std::string shortest(double v) {
  char b[32];
  return {b, std::to_chars(b, b + sizeof b, v).ptr};
}

// A flexion beyond a half turn is no joint's angle: radians read as degrees
// are small, but a unit or export error (1e8, 1e308) is not, and would
// otherwise reach the fit as a number it overflows on.
void check_plausible(const sim::Recording& rec, const sim::Trial& trial) {
  for (std::size_t r = 0; r < trial.joints.size(); ++r)
    for (int j = 0; j < model::kJoints; ++j)
      if (!(std::abs(trial.joints[r][j]) <= kPlausibleJointDeg))
        throw sim::RecordingError(
            rec.path + ":" + std::to_string(line_of_row(rec.path, trial.first_line, r)) +
            ": column " + model::kJointNames[j] + ": " + shortest(trial.joints[r][j]) +
            " degrees is not a joint flexion (plausible: -" + std::to_string(kPlausibleJointDeg) +
            " to " + std::to_string(kPlausibleJointDeg) + ")");
}

bool is_bvh(const std::filesystem::path& p) { return p.extension() == ".bvh"; }

// Joint CSV files (sim/recording) and BVH files (bvh_flexion.cpp): one file,
// or a folder's *.csv then its *.bvh, each in name order.
std::vector<sim::Recording> read_any(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(path, ec))
    return is_bvh(path) ? std::vector{read_bvh_recording(path)} : sim::read_recordings(path);
  std::vector<std::string> bvh;
  bool csv = false;
  for (const auto& e : fs::directory_iterator(path)) {
    if (!e.is_regular_file()) continue;
    if (is_bvh(e.path())) bvh.push_back(e.path().string());
    csv = csv || e.path().extension() == ".csv";
  }
  std::sort(bvh.begin(), bvh.end());
  std::vector<sim::Recording> out;
  if (csv || bvh.empty()) out = sim::read_recordings(path);  // its error names the folder
  for (const auto& f : bvh) out.push_back(read_bvh_recording(f));
  return out;
}

}  // namespace

std::map<std::string, std::string> parse_motion_map(const std::string& text) {
  std::map<std::string, std::string> map;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = std::min(text.find(',', start), text.size());
    const std::string entry = trim(text.substr(start, comma - start));
    start = comma + 1;
    if (entry.empty()) {
      if (comma == text.size()) break;
      throw std::invalid_argument("--motions: empty entry in '" + text + "'");
    }
    const auto eq = entry.find('=');
    const std::string from = trim(entry.substr(0, eq));
    const std::string to = eq == std::string::npos ? from : trim(entry.substr(eq + 1));
    if (from.empty() || to.empty())
      throw std::invalid_argument("--motions: '" + entry + "' needs the form label=motion");
    if (!map.emplace(from, to).second)
      throw std::invalid_argument("--motions: label '" + from + "' is mapped twice");
  }
  return map;
}

std::vector<TrialData> load_trials(const std::string& path, const LabelOptions& labels) {
  std::vector<TrialData> out;
  for (const sim::Recording& rec : read_any(path)) {
    for (const sim::Trial& trial : rec.trials) {
      check_plausible(rec, trial);
      std::string label = labels.source == LabelSource::file
                              ? label_from_file(rec.path, rec.subject)
                              : trial.motion;
      if (!labels.map.empty()) {
        const auto it = labels.map.find(label);
        if (it == labels.map.end()) continue;  // not chosen
        label = it->second;
      }
      if (labels.source == LabelSource::variant && !label.empty())
        label += "/" + label_from_file(rec.path, rec.subject);
      TrialData d;
      d.subject = rec.subject;
      d.motion = label;
      d.origin = rec.path + ":" + std::to_string(trial.first_line);
      d.number = trial.number;
      d.t = trial.t;
      d.joints.assign(trial.joints.begin(), trial.joints.end());
      out.push_back(std::move(d));
    }
  }
  return out;
}

Sensors sensors_of(const Joints& joints) { return sim::sensors_from_joints(joints); }

std::vector<std::string> subjects_of(const std::vector<TrialData>& trials) {
  std::set<std::string> s;
  for (const auto& t : trials) s.insert(t.subject);
  return {s.begin(), s.end()};
}

std::vector<std::string> motions_of(const std::vector<TrialData>& trials) {
  std::set<std::string> s;
  for (const auto& t : trials)
    if (!t.motion.empty()) s.insert(t.motion);
  return {s.begin(), s.end()};
}

}  // namespace glovebridge::fitting
