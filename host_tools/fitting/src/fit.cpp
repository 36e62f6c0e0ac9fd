#include "glovebridge/fitting/fit.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "glovebridge/fitting/least_squares.hpp"
#include "glovebridge/fitting/resample.hpp"
#include "glovebridge/model/model_file.hpp"

namespace glovebridge::fitting {
namespace {

constexpr int joint_index(int finger, int slot) { return finger * model::kSlots + slot; }

// The samples behind pooled fits: every trial at a uniform rate, so a trial
// counts by its duration and not by how often the glove happened to update.
std::vector<TrialData> uniform(const std::vector<const TrialData*>& trials, double rate_hz) {
  std::vector<TrialData> out;
  out.reserve(trials.size());
  for (const TrialData* t : trials) out.push_back(resample_uniform(*t, rate_hz));
  return out;
}

// x = S of `finger`, y = joint (finger, slot), over rows of every trial.
void collect(const std::vector<TrialData>& trials, int finger, int slot, std::vector<double>& x,
             std::vector<double>& y) {
  x.clear();
  y.clear();
  for (const TrialData& t : trials)
    for (const Joints& j : t.joints) {
      x.push_back(sensors_of(j)[static_cast<std::size_t>(finger)]);
      y.push_back(j[static_cast<std::size_t>(joint_index(finger, slot))]);
    }
}

model::Cubic cubic_of(const std::vector<double>& x, const std::vector<double>& y) {
  model::Cubic c;
  c.c = fit_cubic(x, y);
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  c.s_min = *lo;
  c.s_max = *hi;
  return c;
}

}  // namespace

model::Calibration FitOptions::default_calibration() {
  model::Calibration cal;
  cal.gain.fill(0.1);
  cal.offset.fill(-100.0);
  return cal;
}

std::vector<Joints> average_trajectory(const std::vector<const TrialData*>& trials, int points) {
  if (trials.empty()) throw std::invalid_argument("average trajectory: no trials");
  std::vector<Joints> mean(static_cast<std::size_t>(points), Joints{});
  for (const TrialData* t : trials) {
    const std::vector<Joints> r = resample_normalised(*t, points);
    for (std::size_t k = 0; k < r.size(); ++k)
      for (int j = 0; j < model::kJoints; ++j) mean[k][static_cast<std::size_t>(j)] += r[k][j];
  }
  for (Joints& row : mean)
    for (double& v : row) v /= static_cast<double>(trials.size());
  return mean;
}

model::ModelSpec fit_model(const std::vector<TrialData>& trials, const FitOptions& options) {
  if (options.points < 2 || options.points > kMaxPoints)
    throw std::invalid_argument("--points must be 2.." + std::to_string(kMaxPoints) + ", not " +
                                std::to_string(options.points));
  std::map<std::string, std::vector<const TrialData*>> by_motion;
  std::vector<const TrialData*> all;
  for (const TrialData& t : trials) {
    all.push_back(&t);
    if (!t.motion.empty()) by_motion[t.motion].push_back(&t);
  }
  if (all.empty()) throw std::invalid_argument("no trials to fit");
  if (by_motion.empty())
    throw std::invalid_argument(
        "no motion labels: the data needs a `motion` column (or use --label-source file)");
  if (by_motion.size() > static_cast<std::size_t>(kMaxMotions))
    throw std::invalid_argument(std::to_string(by_motion.size()) +
                                " motions, the core holds at most " + std::to_string(kMaxMotions) +
                                ": choose or merge them with --motions");

  model::ModelSpec spec;
  spec.name = options.name;
  spec.method = model::Method::mixed;
  spec.distance = options.distance;
  spec.clamp_cubics = options.clamp_cubics;
  spec.calibration = options.calibration;
  spec.provenance = options.provenance;

  std::vector<double> x, y;
  for (const auto& [name, motion_trials] : by_motion) {
    model::Motion m;
    m.name = name;
    const std::vector<Joints> mean = average_trajectory(motion_trials, options.points);
    for (const Joints& row : mean) m.trajectory.push_back(sensors_of(row));
    const std::vector<TrialData> samples = options.pairing == Pairing::pooled
                                               ? uniform(motion_trials, options.rate_hz)
                                               : std::vector<TrialData>{};
    for (int f = 0; f < model::kFingers; ++f)
      for (int slot = 0; slot < model::kCubicSlots; ++slot) {
        if (options.pairing == Pairing::pooled) {
          collect(samples, f, slot, x, y);
        } else {
          // The paper: averaged angle and averaged S at the same normalised time.
          x.clear();
          y.clear();
          for (const Joints& row : mean) {
            x.push_back(sensors_of(row)[static_cast<std::size_t>(f)]);
            y.push_back(row[static_cast<std::size_t>(joint_index(f, slot))]);
          }
        }
        m.cubic[static_cast<std::size_t>(f)][static_cast<std::size_t>(slot)] = cubic_of(x, y);
      }
    spec.motions.push_back(std::move(m));
  }

  // Eqs. 1-3 and eq. 3's coupling use every trial, labelled or not.
  const std::vector<TrialData> samples = uniform(all, options.rate_hz);
  for (int f = 0; f < model::kFingers; ++f) {
    const auto fi = static_cast<std::size_t>(f);
    std::vector<double> s, j1, j2, j3;
    for (const TrialData& t : samples)
      for (const Joints& row : t.joints) {
        s.push_back(sensors_of(row)[fi]);
        j3.push_back(row[static_cast<std::size_t>(joint_index(f, 0))]);
        j2.push_back(row[static_cast<std::size_t>(joint_index(f, 1))]);
        j1.push_back(row[static_cast<std::size_t>(joint_index(f, 2))]);
      }
    const auto ab = fit_line(s, j3);   // eq. 1
    const auto cd = fit_line(j3, j1);  // eq. 2
    spec.baseline.a[fi] = ab[1];
    spec.baseline.b[fi] = ab[0];
    spec.baseline.c[fi] = cd[1];
    spec.baseline.d[fi] = cd[0];
    if (options.dip == DipFit::fitted) {
      const auto rd = fit_line(j2, j1);
      spec.dip.ratio[fi] = rd[1];
      spec.dip.offset[fi] = rd[0];
    } else {
      spec.dip.ratio[fi] = 2.0 / 3.0;
      spec.dip.offset[fi] = 0.0;
    }
  }
  const std::string problem = model::validate(spec);
  if (!problem.empty()) throw std::invalid_argument("fitted model is not valid: " + problem);
  return spec;
}

Joints LinearMap::apply(const Sensors& s) const {
  Eigen::Matrix<double, model::kFingers + 1, 1> v;
  for (int f = 0; f < model::kFingers; ++f) v(f) = s[static_cast<std::size_t>(f)];
  v(model::kFingers) = 1.0;
  const Eigen::Matrix<double, model::kJoints, 1> r = w * v;
  Joints out;
  for (int j = 0; j < model::kJoints; ++j) out[static_cast<std::size_t>(j)] = r(j);
  return out;
}

LinearMap fit_linear(const std::vector<TrialData>& trials, double rate_hz) {
  std::vector<const TrialData*> all;
  for (const TrialData& t : trials) all.push_back(&t);
  const std::vector<TrialData> samples = uniform(all, rate_hz);
  Eigen::Index n = 0;
  for (const TrialData& t : samples) n += static_cast<Eigen::Index>(t.joints.size());
  if (n == 0) throw std::invalid_argument("linear fit: no samples");
  Eigen::MatrixXd a(n, model::kFingers + 1);
  Eigen::MatrixXd b(n, model::kJoints);
  Eigen::Index i = 0;
  for (const TrialData& t : samples)
    for (const Joints& row : t.joints) {
      const Sensors s = sensors_of(row);
      for (int f = 0; f < model::kFingers; ++f) a(i, f) = s[static_cast<std::size_t>(f)];
      a(i, model::kFingers) = 1.0;
      for (int j = 0; j < model::kJoints; ++j) b(i, j) = row[static_cast<std::size_t>(j)];
      ++i;
    }
  LinearMap map;
  map.w = solve_least_squares(a, b).transpose();
  return map;
}

}  // namespace glovebridge::fitting
