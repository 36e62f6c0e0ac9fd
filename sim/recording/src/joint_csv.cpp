#include "glovebridge/sim/joint_csv.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "glovebridge/files/number_parse.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::sim {
namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    auto comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& column,
                       const std::string& why) {
  std::string where = path + ":" + std::to_string(line) + ": ";
  if (!column.empty()) where += "column " + column + ": ";
  throw RecordingError(where + why);
}

double parse_number(std::string_view cell, const std::string& path, int line,
                    const std::string& column) {
  cell = trim(cell);
  if (cell.empty()) fail(path, line, column, "empty cell");
  const auto v = files::parse_finite(cell);
  if (!v) {
    // Built by appending: GCC 12's -Wrestrict misfires on "'" + std::string at -O2.
    std::string why(1, '\'');
    why.append(cell);
    why.append("' is not a number");
    fail(path, line, column, why);
  }
  return *v;
}

}  // namespace

std::string subject_from_path(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  if (name.size() < 3 || name[0] != 'S') return "";
  std::size_t i = 1;
  while (i < name.size() && name[i] >= '0' && name[i] <= '9') ++i;
  if (i == 1 || i >= name.size() || name[i] != '_') return "";
  return name.substr(0, i);
}

Recording parse_joint_csv(const std::string& text, const std::string& path) {
  Recording rec;
  rec.path = path;
  rec.subject = subject_from_path(path);
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  // Header: find our columns by name.
  if (!std::getline(in, line)) fail(path, 1, "", "empty file (no header row)");
  ++lineno;
  auto header = split(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) {
    std::string name(trim(header[i]));
    if (!col.emplace(name, i).second) fail(path, 1, name, "column named twice");
  }
  auto need = [&](const std::string& name) {
    auto it = col.find(name);
    if (it == col.end()) fail(path, 1, name, "missing column");
    return it->second;
  };
  std::size_t t_col = need("t");
  std::array<std::size_t, kJointColumns> joint_col{};
  for (int j = 0; j < kJointColumns; ++j) joint_col[j] = need(model::kJointNames[j]);
  auto opt = [&](const char* name) {
    auto it = col.find(name);
    return it == col.end() ? std::string::npos : it->second;
  };
  const std::size_t trial_col = opt("trial"), motion_col = opt("motion"),
                    subject_col = opt("subject");

  Trial* cur = nullptr;
  int auto_trial = 0;
  double last_t = -INFINITY;
  int last_trial_value = -1;
  while (std::getline(in, line)) {
    ++lineno;
    if (trim(line).empty()) continue;
    auto cells = split(line);
    if (cells.size() != header.size())
      fail(path, lineno, "",
           "expected " + std::to_string(header.size()) + " cells, found " +
               std::to_string(cells.size()));
    double t = parse_number(cells[t_col], path, lineno, "t");
    int trial_value;
    if (trial_col != std::string::npos) {
      double tv = parse_number(cells[trial_col], path, lineno, "trial");
      // Checked before the cast: a double beyond int's range cast to int is
      // undefined behaviour (UBSan saw 3e9; the release build read 1e10 as
      // something else). NaN fails the comparisons' negation below too.
      constexpr double kMaxTrial = 1000000;
      if (!(tv >= 1 && tv <= kMaxTrial) || tv != std::floor(tv))
        fail(path, lineno, "trial", "trial must be a whole number from 1 to 1000000");
      trial_value = static_cast<int>(tv);
    } else {
      // Without a trial column, a time that goes backwards starts a new repetition.
      trial_value = (t < last_t || cur == nullptr) ? ++auto_trial : auto_trial;
    }
    if (cur == nullptr || trial_value != last_trial_value) {
      rec.trials.push_back(Trial{});
      cur = &rec.trials.back();
      cur->number = trial_value;
      cur->first_line = lineno;
      if (motion_col != std::string::npos) cur->motion = std::string(trim(cells[motion_col]));
      last_trial_value = trial_value;
    }
    if (subject_col != std::string::npos) {
      std::string s(trim(cells[subject_col]));
      if (s.empty()) fail(path, lineno, "subject", "empty cell");
      rec.subject = s;  // the column wins over the file prefix
    }
    JointVector j{};
    for (int k = 0; k < kJointColumns; ++k)
      j[k] = parse_number(cells[joint_col[k]], path, lineno, model::kJointNames[k]);
    cur->t.push_back(t);
    cur->joints.push_back(j);
    last_t = t;
  }
  if (rec.trials.empty()) fail(path, lineno, "", "no data rows");
  return rec;
}

Recording read_joint_csv(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw RecordingError(path + ": cannot open");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_joint_csv(ss.str(), path);
}

std::vector<Recording> read_recordings(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return {read_joint_csv(path)};
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(path))
    if (e.is_regular_file() && e.path().extension() == ".csv") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw RecordingError(path + ": no .csv files in this folder");
  std::vector<Recording> out;
  for (const auto& f : files) out.push_back(read_joint_csv(f));
  return out;
}

}  // namespace glovebridge::sim
