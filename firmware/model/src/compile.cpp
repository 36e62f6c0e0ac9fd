#include "glovebridge/model/compile.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "glovebridge/core/distance_search.hpp"
#include "glovebridge/model/model_file.hpp"

namespace glovebridge::model {
namespace {

// Converts a double to a Q value with F fraction bits (core::from_double), or
// reports why it cannot be represented.
struct Quantiser {
  std::vector<std::string>& errors;

  template <int F>
  core::Fixed<F> q(double v, double limit, const std::string& what) {
    if (!std::isfinite(v)) {
      errors.push_back(what + ": not a finite number");
      return {};
    }
    if (std::fabs(v) > limit) {
      errors.push_back(what + ": " + std::to_string(v) + " is outside +-" + std::to_string(limit));
      return {};
    }
    core::Fixed<F> out;
    if (!core::from_double(v, out))
      errors.push_back(what + ": does not fit its fixed-point format");
    return out;
  }
  core::Q16 q16(double v, double limit, const std::string& what) { return q<16>(v, limit, what); }
};

// Motion p blends `map` (with `square`): the same map as an earlier motion's
// (a variant of the same key motion, equal bit for bit once quantised) is
// stored once, so the variants cost no map of their own. The blend sums
// ratio x (the map's rounded value) per motion, which is the same sum per map.
void add_map(core::Model& m, std::size_t p, const core::JointMap& map,
             const core::SquareTerms& square, std::vector<std::string>& errors,
             const std::string& name) {
  const auto same = [&](int i) {
    if (map.w != m.map[i].w || map.bias != m.map[i].bias) return false;
    if constexpr (core::kMapSquares) return square == m.square[i];
    return true;
  };
  for (int i = 0; i < m.map_count; ++i)
    if (same(i)) {
      m.map_of[p] = static_cast<std::uint8_t>(i);
      return;
    }
  if (m.map_count == core::kMaxMaps) {
    errors.push_back("motion " + name + ": a joint map of its own would be map " +
                     std::to_string(m.map_count + 1) + ", and this build of the core holds " +
                     std::to_string(core::kMaxMaps) + " (GLOVEBRIDGE_MAX_MAPS)");
    return;
  }
  m.map_of[p] = m.map_count;
  m.map[m.map_count] = map;
  if constexpr (core::kMapSquares) m.square[m.map_count] = square;
  ++m.map_count;
}

}  // namespace

CompileResult compile(const ModelSpec& spec) {
  CompileResult res;
  if (std::string why = validate_structure(spec); !why.empty()) {
    res.errors.push_back(why);
    return res;
  }
  Quantiser qz{res.errors};
  core::Model& m = res.model;
  m.method = spec.method == Method::baseline  ? core::Method::baseline
             : spec.method == Method::natural ? core::Method::natural
                                              : core::Method::mixed;
  m.distance = spec.distance == MixDistance::points ? core::MixDistance::points
                                                    : core::MixDistance::polyline;
  m.clamp_cubics = spec.clamp_cubics;
  const double lim = core::kSensorLimitDeg;
  for (int f = 0; f < kFingers; ++f) {
    const std::string fn = kFingerNames[f];
    m.calibration.gain[f] = qz.q<24>(spec.calibration.gain[f], 127.0, "calibration gain " + fn);
    m.calibration.offset[f] =
        qz.q16(spec.calibration.offset[f], 4096.0, "calibration offset " + fn);
    m.dip_ratio[f] = qz.q16(spec.dip.ratio[f], 100.0, "dip ratio " + fn);
    m.dip_offset[f] = qz.q16(spec.dip.offset[f], 4096.0, "dip offset " + fn);
    m.base_a[f] = qz.q16(spec.baseline.a[f], 100.0, "baseline a " + fn);
    m.base_b[f] = qz.q16(spec.baseline.b[f], 4096.0, "baseline b " + fn);
    m.base_c[f] = qz.q16(spec.baseline.c[f], 100.0, "baseline c " + fn);
    m.base_d[f] = qz.q16(spec.baseline.d[f], 4096.0, "baseline d " + fn);
  }
  m.motion_count = static_cast<std::uint8_t>(spec.motions.size());
  for (std::size_t p = 0; p < spec.motions.size(); ++p) {
    const Motion& src = spec.motions[p];
    core::Motion& dst = m.motion[p];
    dst.point_count = static_cast<std::uint8_t>(src.trajectory.size());
    for (std::size_t k = 0; k < src.trajectory.size(); ++k)
      for (int f = 0; f < kFingers; ++f)
        dst.point[k][f] =
            qz.q16(src.trajectory[k][f], lim, "motion " + src.name + " point " + std::to_string(k));
    core::prepare_segments(dst);
    for (int f = 0; f < kFingers; ++f) {
      for (int j = 0; j < kCubicSlots; ++j) {
        const Cubic& c = src.cubic[f][j];
        const std::string what =
            "motion " + src.name + " cubic " + kFingerNames[f] + " slot " + std::to_string(j);
        // a[k] = c[k] * 256^k: the cubic in x = S / 256 (core/model.hpp).
        for (int k = 0; k < 4; ++k)
          dst.cubic[f][j].a[k] =
              qz.q<12>(std::ldexp(c.c[k], 8 * k), 500000.0, what + " c" + std::to_string(k));
        dst.cubic[f][j].s_min = qz.q16(std::fmax(c.s_min, -lim), lim, what + " s_min");
        dst.cubic[f][j].s_max = qz.q16(std::fmin(c.s_max, lim), lim, what + " s_max");
      }
    }
    // The natural method's map: |w| <= 64 keeps every product inside the
    // accumulator's budget (core/src/joint_map.cpp).
    core::JointMap map{};
    core::SquareTerms square{};
    for (int j = 0; j < kJoints; ++j) {
      const std::string what = "motion " + src.name + " map " + kJointNames[j];
      map.bias[j] = qz.q16(src.map.bias[j], 4096.0, what + " bias");
      for (int f = 0; f < kFingers; ++f)
        map.w[j][f] = qz.q16(src.map.w[j][f], 64.0, what + " w " + kFingerNames[f]);
      for (int f = 0; f < kFingers; ++f)
        square[j][f] = qz.q16(src.map.w2[j][f], 1024.0, what + " q " + kFingerNames[f]);
    }
    if (!core::kMapSquares && src.map.has_squares())
      res.errors.push_back("motion " + src.name +
                           ": its map has square terms, which this build of the core leaves out "
                           "(GLOVEBRIDGE_MAP_SQUARES=0)");
    add_map(m, p, map, square, res.errors, src.name);
  }
  if constexpr (core::kMapSquares) {
    m.map_squares = false;
    for (int i = 0; i < m.map_count; ++i)
      for (const auto& joint : m.square[i])
        for (const core::Q16 q : joint) m.map_squares = m.map_squares || q.raw != 0;
  }
  for (int j = 0; j < kJoints; ++j) {
    m.angle_min[j] = qz.q16(spec.angle_min[j], 4096.0, std::string("range min ") + kJointNames[j]);
    m.angle_max[j] = qz.q16(spec.angle_max[j], 4096.0, std::string("range max ") + kJointNames[j]);
  }
  if (spec.mix.sigma_deg > 0) {
    // Below 1/256 degree sigma would vanish in the filter's Q8 distances.
    if (spec.mix.sigma_deg < 0.01 || spec.mix.sigma_deg > 512)
      res.errors.push_back("mix sigma " + std::to_string(spec.mix.sigma_deg) +
                           " is outside 0.01..512 degrees");
    m.mix.sigma = qz.q16(spec.mix.sigma_deg, 512.0, "mix sigma");
    m.mix.stay = qz.q<30>(spec.mix.stay, 1.0, "mix stay");
    if (spec.mix.reset > 0) {
      const OpenHand open = open_hand(spec.motions);
      for (int f = 0; f < kFingers; ++f)
        m.mix.open[f] = qz.q16(open.pose[f], core::kSensorLimitDeg,
                               std::string("open hand ") + kFingerNames[f]);
      // Q32 deg^2, as the core's (S - open)^2 sums; radius <= 4096 deg.
      const double radius = std::fmin(spec.mix.reset * open.extent, 4096.0);
      m.mix.reset_d2 = static_cast<std::int64_t>(std::llround(std::ldexp(radius * radius, 32)));
    }
    // Restart weights only where they are not even (a motion with variants):
    // the core's zeros mean the even 1 / count.
    const std::vector<double> w = restart_weights(spec.motions);
    const bool even = std::all_of(w.begin(), w.end(), [&](double v) { return v == w.front(); });
    if (!even && w.size() > 1 && w.size() <= static_cast<std::size_t>(core::kMaxMotions)) {
      std::int64_t total = 0;
      std::size_t largest = 0;
      for (std::size_t q = 0; q < w.size(); ++q) {
        m.mix.restart[q] = static_cast<std::int32_t>(std::llround(std::ldexp(w[q], 30)));
        total += m.mix.restart[q];
        if (w[q] > w[largest]) largest = q;
      }
      // The rounding's few LSB go to the largest, so the restart sums to 1.0.
      m.mix.restart[largest] += static_cast<std::int32_t>((std::int64_t{1} << 30) - total);
    }
  }
  if (spec.smooth.enabled) {
    const Smoothing& sm = spec.smooth;
    m.smooth.enabled = true;
    if (!(sm.rate_hz >= 1 && sm.rate_hz <= 10000))
      res.errors.push_back("smoothing rate must be 1..10000 Hz");
    m.smooth.rate_hz =
        static_cast<std::uint16_t>(std::lround(std::fmin(std::fmax(sm.rate_hz, 1), 10000)));
    m.smooth.min_cutoff_hz = qz.q16(sm.min_cutoff_hz, 10000.0, "smoothing min cut-off");
    m.smooth.beta = qz.q<24>(sm.beta, 100.0, "smoothing beta");
    const double w = 2 * M_PI * sm.d_cutoff_hz;
    m.smooth.d_alpha = qz.q<30>(w / (w + sm.rate_hz), 1.0, "smoothing d cut-off");
  }
  return res;
}

}  // namespace glovebridge::model
