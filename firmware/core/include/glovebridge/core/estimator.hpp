#pragma once
// One estimator step: raw counts -> eq. 4 -> motion mix (eq. 5) -> blended
// cubics (eqs. 6-8) -> eq. 3, or the baseline (eqs. 1-3), or the natural
// method (natural.hpp). No heap, no exceptions, no I/O: the step reads the
// model and writes the output; the natural method's filters keep a few bytes
// of state here, from one frame to the next.
#include "glovebridge/core/model.hpp"
#include "glovebridge/core/natural.hpp"
#include "glovebridge/core/normalise.hpp"
#include "glovebridge/core/output.hpp"

namespace glovebridge::core {

class Estimator {
 public:
  // The model must outlive the estimator (on a microcontroller it is in flash).
  explicit Estimator(const Model& model) : model_(&model) {}
  // A new model starts from a clear state (its motions may differ).
  void set_model(const Model& model) {
    model_ = &model;
    reset();
  }
  const Model& model() const { return *model_; }

  void step(const Counts& counts, Output& out);
  // Forget the filters' history: the next frame is treated as the first (a new
  // recording, a glove plugged in again).
  void reset() { state_ = NaturalState{}; }

 private:
  // Not named step_*: callgrind_step.sh toggles collection on Estimator::step*.
  void run_natural(Output& out);

  const Model* model_;
  NaturalState state_{};
};

}  // namespace glovebridge::core
