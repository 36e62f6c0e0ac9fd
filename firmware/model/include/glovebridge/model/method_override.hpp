#pragma once
// The one place a `--method` name becomes the model that runs: used by the
// bridge (glovebridge --method) and by evaluation (glovectl eval --method), so
// both run the same maths on the same model file (tests/bridge/test_method_override.cpp).
#include <optional>
#include <string_view>
#include <vector>

#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::model {

enum class MethodOverride {
  as_file,       // "default": the model as its file says
  paper,         // eqs. 3-8 as written: polyline distances, no clamp, dip = 2/3 joint 2
  paper_points,  // the same with the nearest sample point as the distance
  baseline,      // the single-motion method, eqs. 1-3, with the model's coefficients
  equal_split,   // eqs. 1-3 with a = 1/2, b = 0, c = 2/3, d = 0: no fitting at all
};

// "default", "paper", "paper-points", "baseline", "equal-split"; nullopt otherwise.
std::optional<MethodOverride> parse_method_override(std::string_view name);
const char* method_override_name(MethodOverride m);
// Every method in the order above: the one list a tool's --method offers from.
std::vector<MethodOverride> method_overrides();

// The model `m` runs, from the model as stored. `paper` means the paper's eq. 3
// too: a fitted DIP coupling (`glovectl fit --dip fit`) is reset to 2/3, 0.
ModelSpec apply_method_override(MethodOverride m, ModelSpec spec);

}  // namespace glovebridge::model
