#pragma once
// --method for the bridge: selects how the model's maths runs, through the
// shared model::apply_method_override (the same function glovectl eval uses).
//   default       the model as its file says (the shipped one: the natural method)
//   paper         eqs. 3-8 as written: polyline distances, no range clamp, dip = 2/3
//   paper-points  the same with the nearest sample point as the distance
//   baseline      the single-motion method, eqs. 1-3
#include <stdexcept>
#include <string>
#include <vector>

#include "glovebridge/model/method_override.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::bridge {

// The bridge runs every method but equal-split (an evaluation yardstick with no
// fitted numbers, nothing to wear).
inline bool bridge_runs(model::MethodOverride m) { return m != model::MethodOverride::equal_split; }

inline std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (const auto m : model::method_overrides())
    if (bridge_runs(m)) names.emplace_back(model::method_override_name(m));
  return names;
}

inline void apply_method(const std::string& name, model::ModelSpec& spec) {
  const auto m = model::parse_method_override(name);
  if (!m || !bridge_runs(*m)) throw std::invalid_argument("unknown method '" + name + "'");
  spec = model::apply_method_override(*m, std::move(spec));
}

}  // namespace glovebridge::bridge
