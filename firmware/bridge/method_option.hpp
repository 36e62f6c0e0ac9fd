#pragma once
// --method for the bridge and tools: selects how the model's maths runs.
//   default       the model as its file says (the shipped one: the natural method)
//   paper         eqs. 4-8 as written: polyline distances, no range clamp
//   paper-points  the same with the nearest sample point as the distance
//   baseline      the single-motion method, eqs. 1-3
#include <stdexcept>
#include <string>
#include <vector>

#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::bridge {

inline std::vector<std::string> method_names() {
  return {"default", "paper", "paper-points", "baseline"};
}

inline void apply_method(const std::string& name, model::ModelSpec& spec) {
  if (name == "default") return;
  if (name == "baseline") {
    spec.method = model::Method::baseline;
    return;
  }
  if (name == "paper" || name == "paper-points") {
    spec.method = model::Method::mixed;
    spec.distance = name == "paper" ? model::MixDistance::polyline : model::MixDistance::points;
    spec.clamp_cubics = false;
    return;
  }
  throw std::invalid_argument("unknown method '" + name + "'");
}

}  // namespace glovebridge::bridge
