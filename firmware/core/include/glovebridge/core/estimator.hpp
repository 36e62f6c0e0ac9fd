#pragma once
// One estimator step: raw counts -> eq. 4 -> motion mix (eq. 5) -> blended
// cubics (eqs. 6-8) -> eq. 3, or the baseline (eqs. 1-3). No heap, no
// exceptions, no I/O: the step only reads the model and writes the output.
#include "glovebridge/core/model.hpp"
#include "glovebridge/core/normalise.hpp"
#include "glovebridge/core/output.hpp"

namespace glovebridge::core {

class Estimator {
 public:
  // The model must outlive the estimator (on a microcontroller it is in flash).
  explicit Estimator(const Model& model) : model_(&model) {}
  void set_model(const Model& model) { model_ = &model; }
  const Model& model() const { return *model_; }

  void step(const Counts& counts, Output& out) const;

 private:
  const Model* model_;
};

}  // namespace glovebridge::core
