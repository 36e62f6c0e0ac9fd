#pragma once
// The methods `glovectl eval --method` compares, and the estimators that run
// them frame by frame: the fixed-point core, its double reference, or (for
// `linear`, which is no core model) a host-side affine map.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glovebridge/core/capacity.hpp"
#include "glovebridge/fitting/dataset.hpp"
#include "glovebridge/fitting/fit.hpp"
#include "glovebridge/model/model_spec.hpp"
#include "glovebridge/sim/sensor_model.hpp"

namespace glovebridge::evaluation {

enum class EvalMethod {
  equal_split,    // mcp = pip = S/2, dip = 2/3 pip: no fitting at all
  baseline,       // eqs. 1-3
  linear,         // least squares, 5 readings + bias -> 15 joints
  paper,          // eqs. 4-8 and eq. 3 as written, polyline distances
  paper_points,   // the same, distance to the nearest trajectory point
  default_model,  // what glovebridge ships: the model as fitted (at first `paper`)
};

std::optional<EvalMethod> parse_method(const std::string& name);
const char* method_name(EvalMethod m);
std::vector<std::string> method_names();
// Whether the method needs a fitted mixed model (and so motion labels).
bool needs_model(EvalMethod m);

// One ratio per motion the core can mix (core/capacity.hpp).
inline constexpr int kMaxRatios = core::kMaxMotions;

struct Prediction {
  fitting::Joints angle{};
  std::array<double, kMaxRatios> ratio{};
  int motion_count = 0;  // 0: the method has no motion mix
};

class FrameEstimator {
 public:
  virtual ~FrameEstimator() = default;
  virtual void reset() {}  // a new trial starts (for estimators with state)
  virtual void step(const sim::CountVector& counts, Prediction& out) = 0;
};

// The model a method runs, from a fitted (or read) model: `paper` forces the
// literal form (polyline, no clamping, dip = 2/3 joint 2), `baseline` switches
// to eqs. 1-3, `equal-split` is eqs. 1-3 with a = 1/2, b = 0, c = 2/3, d = 0
// (joint 3 = S/2, joint 1 = S/3, joint 2 = 1.5 joint 1 = S/2), `default` keeps it.
model::ModelSpec spec_for(EvalMethod m, const model::ModelSpec& fitted);

// Throws std::invalid_argument with model::compile's errors when the model does
// not fit the core's fixed-point formats.
std::unique_ptr<FrameEstimator> make_core_estimator(const model::ModelSpec& spec);
std::unique_ptr<FrameEstimator> make_reference_estimator(const model::ModelSpec& spec);
// Eq. 4 with `cal`, then the map.
std::unique_ptr<FrameEstimator> make_linear_estimator(const fitting::LinearMap& map,
                                                      const model::Calibration& cal);

}  // namespace glovebridge::evaluation
