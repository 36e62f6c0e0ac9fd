#pragma once
// What the natural method's step tests share: numbers in Q16, distances, and a
// natural-method model over curved trajectories.
#include <cmath>
#include <cstdint>
#include <initializer_list>

#include "glovebridge/core/natural.hpp"
#include "glovebridge/model/compile.hpp"
#include "test_models.hpp"

namespace glovebridge::core::natural_test {

inline core::Q16 q(double v) {
  return core::Q16::from_raw(static_cast<std::int32_t>(std::lround(v * 65536)));
}

inline core::Distances distances(std::initializer_list<double> deg) {
  core::Distances l{};
  int i = 0;
  for (double d : deg) l[i++] = static_cast<std::uint32_t>(std::lround(d * 65536));
  return l;
}

// S far from any open hand: the filters below have no reset (reset_d2 0).
inline const core::Sensors kFar{};

// A natural-method model over curved trajectories, every joint's range lo..hi.
inline model::ModelSpec natural_model(int motions, double lo, double hi) {
  auto spec = test_models::curved_model(motions, 8, 1);
  spec.method = model::Method::natural;
  spec.angle_min.fill(lo);
  spec.angle_max.fill(hi);
  return spec;
}

inline std::int32_t sum(const core::Ratios& r, int n) {
  std::int32_t s = 0;
  for (int i = 0; i < n; ++i) s += r[i].raw;
  return s;
}

}  // namespace glovebridge::core::natural_test
