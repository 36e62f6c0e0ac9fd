#include "glovebridge/reference/reference_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glovebridge/model/eq4.hpp"

namespace glovebridge::reference {
namespace {

constexpr double kSensorLimit = 512.0;  // the core saturates S here too

double dist_to_point(const Sensors& s, const std::array<double, model::kFingers>& p) {
  double d2 = 0;
  for (int f = 0; f < model::kFingers; ++f) d2 += (s[f] - p[f]) * (s[f] - p[f]);
  return std::sqrt(d2);
}

double dist_to_segment(const Sensors& s, const std::array<double, model::kFingers>& a,
                       const std::array<double, model::kFingers>& b) {
  double dot = 0, len2 = 0;
  for (int f = 0; f < model::kFingers; ++f) {
    dot += (s[f] - a[f]) * (b[f] - a[f]);
    len2 += (b[f] - a[f]) * (b[f] - a[f]);
  }
  const double t = len2 > 0 ? std::clamp(dot / len2, 0.0, 1.0) : 0.0;
  double d2 = 0;
  for (int f = 0; f < model::kFingers; ++f) {
    const double r = s[f] - (a[f] + t * (b[f] - a[f]));
    d2 += r * r;
  }
  return std::sqrt(d2);
}

double cubic(const std::array<double, 4>& c, double s) {
  return ((c[3] * s + c[2]) * s + c[1]) * s + c[0];
}

void couple_distal(const model::ModelSpec& spec, Angles& a) {
  for (int f = 0; f < model::kFingers; ++f)
    a[f * 3 + 2] = spec.dip.ratio[f] * a[f * 3 + 1] + spec.dip.offset[f];
}

}  // namespace

Sensors normalise(const model::Calibration& cal, const Counts& counts) {
  Sensors s{};
  for (int f = 0; f < model::kFingers; ++f) {
    s[f] = model::eq4_sensor(cal, f, counts[f]);
  }
  return s;
}

std::array<double, kMaxMotions> motion_distances(const model::ModelSpec& spec, const Sensors& s) {
  std::array<double, kMaxMotions> l{};
  for (std::size_t p = 0; p < spec.motions.size() && p < kMaxMotions; ++p) {
    const auto& tr = spec.motions[p].trajectory;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < tr.size(); ++k) {
      best = std::min(best, dist_to_point(s, tr[k]));
      if (spec.distance == model::MixDistance::polyline && k + 1 < tr.size())
        best = std::min(best, dist_to_segment(s, tr[k], tr[k + 1]));
    }
    l[p] = best;
  }
  return l;
}

std::array<double, kMaxMotions> mix_ratios(const std::array<double, kMaxMotions>& l, int count) {
  std::array<double, kMaxMotions> r{};
  int hits = 0;
  for (int p = 0; p < count; ++p) hits += (l[p] == 0.0);
  if (hits > 0) {
    for (int p = 0; p < count; ++p) r[p] = l[p] == 0.0 ? 1.0 / hits : 0.0;
    return r;
  }
  double sum = 0;
  for (int p = 0; p < count; ++p) sum += 1.0 / l[p];
  for (int p = 0; p < count; ++p) r[p] = (1.0 / l[p]) / sum;
  return r;
}

// Each finger's two fitted joints from slot_angle(finger, slot), then eq. 3 for
// the third: the frame both blends below share.
template <typename SlotAngle>
Angles per_slot(const model::ModelSpec& spec, SlotAngle slot_angle) {
  Angles a{};
  for (int f = 0; f < model::kFingers; ++f)
    for (int j = 0; j < model::kCubicSlots; ++j) a[f * 3 + j] = slot_angle(f, j);
  couple_distal(spec, a);
  return a;
}

Angles blend_coefficients(const model::ModelSpec& spec, const std::array<double, kMaxMotions>& r,
                          const Sensors& s) {
  return per_slot(spec, [&](int f, int j) {
    std::array<double, 4> mixed{};  // eq. 8
    for (std::size_t p = 0; p < spec.motions.size(); ++p)
      for (int k = 0; k < 4; ++k) mixed[k] += r[p] * spec.motions[p].cubic[f][j].c[k];
    return cubic(mixed, s[f]);
  });
}

Angles blend_angles(const model::ModelSpec& spec, const std::array<double, kMaxMotions>& r,
                    const Sensors& s) {
  return per_slot(spec, [&](int f, int j) {
    double sum = 0;
    for (std::size_t p = 0; p < spec.motions.size(); ++p) {
      const model::Cubic& c = spec.motions[p].cubic[f][j];
      const double x = spec.clamp_cubics ? std::clamp(s[f], c.s_min, c.s_max) : s[f];
      sum += r[p] * cubic(c.c, x);
    }
    return sum;
  });
}

Angles baseline(const model::ModelSpec& spec, const Sensors& s) {
  Angles a{};
  for (int f = 0; f < model::kFingers; ++f) {
    const double j3 = spec.baseline.a[f] * s[f] + spec.baseline.b[f];
    const double j1 = spec.baseline.c[f] * j3 + spec.baseline.d[f];
    a[f * 3 + 0] = j3;
    a[f * 3 + 1] = j1 * 1.5;  // eq. 3 solved for joint 2
    a[f * 3 + 2] = j1;
  }
  return a;
}

Output estimate_from_sensors(const model::ModelSpec& spec, const Sensors& s_in) {
  Output out;
  for (int f = 0; f < model::kFingers; ++f)
    out.s[f] = std::clamp(s_in[f], -kSensorLimit, kSensorLimit);
  if (spec.method == model::Method::baseline || spec.motions.empty()) {
    out.angle_deg = baseline(spec, out.s);
    return out;
  }
  out.motion_count = static_cast<int>(spec.motions.size());
  out.ratio = mix_ratios(motion_distances(spec, out.s), out.motion_count);
  // The core blends coefficients (eq. 8) unless the model clamps each cubic to
  // its fitted range, which only angle blending can honour.
  out.angle_deg = spec.clamp_cubics ? blend_angles(spec, out.ratio, out.s)
                                    : blend_coefficients(spec, out.ratio, out.s);
  return out;
}

Output estimate(const model::ModelSpec& spec, const Counts& counts) {
  return estimate_from_sensors(spec, normalise(spec.calibration, counts));
}

Angles map_joints(const model::ModelSpec& spec, const std::array<double, kMaxMotions>& r,
                  const Sensors& s) {
  Angles a{};
  for (int j = 0; j < model::kJoints; ++j) {
    double sum = 0;
    for (std::size_t p = 0; p < spec.motions.size(); ++p) {
      const model::JointMap& m = spec.motions[p].map;
      double v = m.bias[j];
      for (int f = 0; f < model::kFingers; ++f)
        v += m.w[j][f] * s[f] + m.w2[j][f] * (s[f] / 100) * (s[f] / 100);
      sum += r[p] * v;
    }
    a[j] = std::clamp(sum, spec.angle_min[j], spec.angle_max[j]);
  }
  return a;
}

Output Tracker::step(const Counts& counts) {
  return step_sensors(normalise(spec_.calibration, counts));
}

Output Tracker::step_sensors(const Sensors& s_in) {
  if (spec_.method != model::Method::natural || spec_.motions.empty())
    return estimate_from_sensors(spec_, s_in);
  Output out;
  for (int f = 0; f < model::kFingers; ++f)
    out.s[f] = std::clamp(s_in[f], -kSensorLimit, kSensorLimit);
  const int n = static_cast<int>(spec_.motions.size());
  const model::Smoothing& sm = spec_.smooth;
  if (sm.enabled) {
    // The 1-euro filter, on the speed of the residual (core/src/smoothing.cpp).
    if (!primed_) {
      s_hat_ = out.s;
      speed_hat_ = Sensors{};
    } else {
      const double rate = std::round(sm.rate_hz);
      const double wd = 2 * M_PI * sm.d_cutoff_hz;
      const double d_alpha = wd / (wd + rate);
      for (int f = 0; f < model::kFingers; ++f) {
        const double speed = std::clamp((out.s[f] - s_hat_[f]) * rate, -32768.0, 32768.0);
        speed_hat_[f] += d_alpha * (speed - speed_hat_[f]);
        // The core saturates the speed at 32768 deg/s and holds fc below 5 kHz.
        speed_hat_[f] = std::clamp(speed_hat_[f], -32768.0, 32768.0);
        const double fc = std::min(sm.min_cutoff_hz + sm.beta * std::fabs(speed_hat_[f]), 5000.0);
        const double w = 2 * M_PI * fc;
        const double alpha = w / (w + rate);
        s_hat_[f] += alpha * (out.s[f] - s_hat_[f]);
        out.s[f] = s_hat_[f];
      }
    }
  }
  const std::array<double, kMaxMotions> l = motion_distances(spec_, out.s);
  out.motion_count = n;
  if (spec_.mix.sigma_deg > 0) {
    double open_d2 = 0;  // the open-hand reset (core/src/mix_filter.cpp)
    for (int f = 0; f < model::kFingers; ++f) open_d2 += std::pow(out.s[f] - open_.pose[f], 2);
    const double radius = spec_.mix.reset * open_.extent;
    if (!primed_ || (spec_.mix.reset > 0 && open_d2 < radius * radius)) {
      belief_ = {};
      for (int p = 0; p < n; ++p) belief_[p] = weight_[p];
    }
    double l2_min = std::numeric_limits<double>::infinity();
    for (int p = 0; p < n; ++p) l2_min = std::min(l2_min, l[p] * l[p]);
    const double two_var = 2 * spec_.mix.sigma_deg * spec_.mix.sigma_deg;
    const double stay = spec_.mix.stay;
    std::array<double, kMaxMotions> post{};
    double sum = 0;
    for (int p = 0; p < n; ++p) {
      // With variants a change of motion is a fresh draw from the weights;
      // without, an even spread over the other motions.
      const double prior = n <= 1 ? belief_[p]
                           : weighted_
                               ? stay * belief_[p] + (1 - stay) * weight_[p]
                               : stay * belief_[p] + (1 - stay) * (1 - belief_[p]) / (n - 1);
      post[p] = prior * std::exp(-(l[p] * l[p] - l2_min) / two_var);
      sum += post[p];
    }
    for (int p = 0; p < n; ++p) belief_[p] = post[p] / sum;
    out.ratio = belief_;
  } else {
    out.ratio = mix_ratios(l, n);
  }
  out.angle_deg = map_joints(spec_, out.ratio, out.s);
  primed_ = true;
  return out;
}

}  // namespace glovebridge::reference
