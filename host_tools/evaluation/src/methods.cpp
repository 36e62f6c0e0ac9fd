#include "glovebridge/evaluation/methods.hpp"

#include <optional>
#include <stdexcept>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/model/compile.hpp"
#include "glovebridge/model/method_override.hpp"
#include "glovebridge/reference/reference_estimator.hpp"

namespace glovebridge::evaluation {
namespace {

// The evaluation's methods are the model's (model::method_overrides(), whose
// names the bridge's --method takes too) and `linear`, a yardstick only the
// evaluation has; the names come from the model's one list.
struct Named {
  EvalMethod method;
  std::optional<model::MethodOverride> as;  // none: linear
};
constexpr Named kMethods[] = {
    {EvalMethod::equal_split, model::MethodOverride::equal_split},
    {EvalMethod::baseline, model::MethodOverride::baseline},
    {EvalMethod::linear, std::nullopt},
    {EvalMethod::paper, model::MethodOverride::paper},
    {EvalMethod::paper_points, model::MethodOverride::paper_points},
    {EvalMethod::default_model, model::MethodOverride::as_file},
};

const char* name_of(const Named& m) { return m.as ? model::method_override_name(*m.as) : "linear"; }

class CoreEstimator final : public FrameEstimator {
 public:
  explicit CoreEstimator(const core::Model& m) : model_(m), estimator_(model_) {}
  void reset() override { estimator_.reset(); }
  void step(const sim::CountVector& counts, Prediction& out) override {
    core::Output o;
    estimator_.step(counts, o);
    for (std::size_t j = 0; j < out.angle.size(); ++j) out.angle[j] = core::to_double(o.angle[j]);
    out.motion_count = o.motion_count;
    for (std::size_t p = 0; p < out.ratio.size(); ++p)
      out.ratio[p] = p < o.ratio.size() ? core::to_double(o.ratio[p]) : 0.0;
  }

 private:
  core::Model model_;  // owned here: the core keeps a pointer to it
  core::Estimator estimator_;
};

class ReferenceEstimator final : public FrameEstimator {
 public:
  explicit ReferenceEstimator(model::ModelSpec spec) : tracker_(std::move(spec)) {}
  void reset() override { tracker_.reset(); }
  void step(const sim::CountVector& counts, Prediction& out) override {
    const reference::Output o = tracker_.step(counts);
    out.angle = o.angle_deg;
    out.motion_count = o.motion_count;
    for (std::size_t p = 0; p < out.ratio.size(); ++p)
      out.ratio[p] = p < o.ratio.size() ? o.ratio[p] : 0.0;
  }

 private:
  reference::Tracker tracker_;
};

class LinearEstimator final : public FrameEstimator {
 public:
  LinearEstimator(fitting::LinearMap map, const model::Calibration& cal)
      : map_(std::move(map)), cal_(cal) {}
  void step(const sim::CountVector& counts, Prediction& out) override {
    const reference::Sensors s = reference::normalise(cal_, counts);
    out.angle = map_.apply(s);
    out.motion_count = 0;
  }

 private:
  fitting::LinearMap map_;
  model::Calibration cal_;
};

}  // namespace

std::optional<EvalMethod> parse_method(const std::string& name) {
  for (const auto& m : kMethods)
    if (name == name_of(m)) return m.method;
  return std::nullopt;
}

const char* method_name(EvalMethod method) {
  for (const auto& m : kMethods)
    if (m.method == method) return name_of(m);
  return "?";
}

std::vector<std::string> method_names() {
  std::vector<std::string> out;
  for (const auto& m : kMethods) out.emplace_back(name_of(m));
  return out;
}

bool needs_model(EvalMethod m) { return m != EvalMethod::equal_split && m != EvalMethod::linear; }

model::ModelSpec spec_for(EvalMethod m, const model::ModelSpec& fitted) {
  // linear has no core model: its spec only carries eq. 4's line, as the file's.
  for (const auto& n : kMethods)
    if (n.method == m && n.as) return model::apply_method_override(*n.as, fitted);
  return model::apply_method_override(model::MethodOverride::as_file, fitted);
}

std::unique_ptr<FrameEstimator> make_core_estimator(const model::ModelSpec& spec) {
  const model::CompileResult compiled = model::compile(spec);
  if (!compiled.ok()) {
    std::string msg = "model '" + spec.name + "' does not compile for the core:";
    for (const auto& e : compiled.errors) msg += "\n  " + e;
    throw std::invalid_argument(msg);
  }
  return std::make_unique<CoreEstimator>(compiled.model);
}

std::unique_ptr<FrameEstimator> make_reference_estimator(const model::ModelSpec& spec) {
  return std::make_unique<ReferenceEstimator>(spec);
}

std::unique_ptr<FrameEstimator> make_linear_estimator(const fitting::LinearMap& map,
                                                      const model::Calibration& cal) {
  return std::make_unique<LinearEstimator>(map, cal);
}

}  // namespace glovebridge::evaluation
