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

inline std::vector<std::string> method_names() {
  return {"default", "paper", "paper-points", "baseline"};
}

inline void apply_method(const std::string& name, model::ModelSpec& spec) {
  const auto m = model::parse_method_override(name);
  if (!m || *m == model::MethodOverride::equal_split)
    throw std::invalid_argument("unknown method '" + name + "'");
  spec = model::apply_method_override(*m, std::move(spec));
}

}  // namespace glovebridge::bridge
