#include "glovebridge/evaluation/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace glovebridge::evaluation {
namespace {

using json = Json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json dominant_json(const Metrics& m) {
  return m.has_ratios && m.dominant.frames > 0 ? json(m.dominant.share()) : json(nullptr);
}

// Mean of the folds' values for one key path, over the folds where it is a number.
json mean_of(const std::vector<json>& folds, const std::vector<std::string>& path) {
  double sum = 0;
  int n = 0;
  for (const json& f : folds) {
    const json* v = &f;
    for (const auto& key : path) {
      if (!v->is_object() || !v->contains(key)) {
        v = nullptr;
        break;
      }
      v = &(*v)[key];
    }
    if (v && v->is_number()) {
      sum += v->get<double>();
      ++n;
    }
  }
  return n ? json(sum / n) : json(nullptr);
}

std::string fmt(const json& v, const char* pattern = "%6.2f") {
  if (!v.is_number()) return "     -";
  char buf[32];
  std::snprintf(buf, sizeof buf, pattern, v.get<double>());
  return buf;
}

}  // namespace

Json metrics_json(const Metrics& m) {
  json j;
  j["frames"] = m.frames;
  j["overall_rms_deg"] = number_or_null(m.overall.rms());
  j["overall_mae_deg"] = number_or_null(m.overall.mae());
  j["rms14_deg"] = number_or_null(m.without_cmc.rms());
  json jr = json::object(), ja = json::object();
  for (int i = 0; i < model::kJoints; ++i) {
    jr[model::kJointNames[static_cast<std::size_t>(i)]] =
        number_or_null(m.joint[static_cast<std::size_t>(i)].rms());
    ja[model::kJointNames[static_cast<std::size_t>(i)]] =
        number_or_null(m.joint[static_cast<std::size_t>(i)].mae());
  }
  j["joint_rms_deg"] = jr;
  j["joint_mae_deg"] = ja;
  json gr = json::object(), ga = json::object();
  for (int g = 0; g < kGroups; ++g) {
    gr[kGroupNames[static_cast<std::size_t>(g)]] =
        number_or_null(m.group[static_cast<std::size_t>(g)].rms());
    ga[kGroupNames[static_cast<std::size_t>(g)]] =
        number_or_null(m.group[static_cast<std::size_t>(g)].mae());
  }
  j["group_rms_deg"] = gr;
  j["group_mae_deg"] = ga;
  json mr = json::object(), ma = json::object();
  for (const auto& [label, e] : m.motion) {
    if (label.empty()) continue;
    mr[label] = number_or_null(e.rms());
    ma[label] = number_or_null(e.mae());
  }
  j["motion_rms_deg"] = mr;
  j["motion_mae_deg"] = ma;
  j["dominant_motion_accuracy"] = dominant_json(m);
  json dm = json::object();
  if (m.has_ratios)
    for (const auto& [label, h] : m.dominant_by_motion) dm[label] = number_or_null(h.share());
  j["dominant_motion_by_motion"] = dm;
  j["dominant_motion_frames"] = m.has_ratios ? json(m.dominant.frames) : json(0);
  return j;
}

Json folds_json(const std::vector<Fold>& folds) {
  std::vector<json> fj;
  Metrics pooled;
  long long frames = 0;
  for (const Fold& f : folds) {
    json one = metrics_json(f.metrics);
    one["name"] = f.name;
    if (!f.metrics.tuned.empty()) one["tuned"] = f.metrics.tuned;
    fj.push_back(one);
    pooled.merge(f.metrics);
    frames += f.metrics.frames;
  }
  json j;
  j["frames"] = frames;
  for (const char* key :
       {"overall_rms_deg", "overall_mae_deg", "rms14_deg", "dominant_motion_accuracy"})
    j[key] = mean_of(fj, {key});
  for (const char* table : {"joint_rms_deg", "joint_mae_deg", "group_rms_deg", "group_mae_deg",
                            "motion_rms_deg", "motion_mae_deg", "dominant_motion_by_motion"}) {
    std::vector<std::string> keys;  // first-seen order: CSV order for joints
    for (const json& f : fj)
      for (const auto& [k, v] : f[table].items())
        if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
    json t = json::object();
    for (const auto& k : keys) t[k] = mean_of(fj, {table, k});
    j[table] = t;
  }
  j["pooled"] = metrics_json(pooled);
  j["folds"] = fj;
  return j;
}

std::string metrics_text(const Json& r) {
  std::string out;
  auto line = [&](const std::string& s) { out += s + "\n"; };
  line("frames " + std::to_string(r.value("frames", 0LL)) +
       (r.contains("folds") ? " (mean of " + std::to_string(r["folds"].size()) + " folds)" : ""));
  line("overall        RMS " + fmt(r["overall_rms_deg"]) + "  MAE " + fmt(r["overall_mae_deg"]));
  if (r.contains("rms14_deg"))
    line("14 joints      RMS " + fmt(r["rms14_deg"]) + "  (no thumb_cmc)");
  for (const auto& [g, v] : r["group_rms_deg"].items())
    line("group " + g + std::string(9 - std::min<std::size_t>(8, g.size()), ' ') + "RMS " + fmt(v) +
         "  MAE " + fmt(r["group_mae_deg"][g]));
  for (const auto& [k, v] : r["motion_rms_deg"].items())
    line("motion " + k + std::string(k.size() < 8 ? 8 - k.size() : 1, ' ') + "RMS " + fmt(v) +
         "  MAE " + fmt(r["motion_mae_deg"][k]) +
         (r["dominant_motion_by_motion"].contains(k)
              ? "  dominant " +
                    fmt(json(100 * r["dominant_motion_by_motion"][k].get<double>()), "%5.1f") + " %"
              : ""));
  for (const auto& [k, v] : r["joint_rms_deg"].items())
    line("joint " + k + std::string(k.size() < 12 ? 12 - k.size() : 1, ' ') + "RMS " + fmt(v) +
         "  MAE " + fmt(r["joint_mae_deg"][k]));
  const json& d = r["dominant_motion_accuracy"];
  line("dominant motion, 2nd half of trials: " +
       (d.is_number() ? fmt(json(100 * d.get<double>()), "%.1f") + " %" : std::string("n/a")));
  if (r.contains("folds"))
    for (const json& f : r["folds"])
      line("fold " + f.value("name", std::string("?")) + "  RMS " + fmt(f["overall_rms_deg"]) +
           "  MAE " + fmt(f["overall_mae_deg"]) + "  frames " +
           std::to_string(f.value("frames", 0LL)));
  return out;
}

}  // namespace glovebridge::evaluation
