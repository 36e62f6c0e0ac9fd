#pragma once
// Turns the double-precision ModelSpec into the fixed-point core::Model. This is
// the one place where floating point meets the core's Q formats; every value is
// range-checked here, so the core can trust its model.
#include <string>
#include <vector>

#include "glovebridge/core/model.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::model {

struct CompileResult {
  core::Model model{};
  std::vector<std::string> errors;  // empty on success
  bool ok() const { return errors.empty(); }
};

CompileResult compile(const ModelSpec& spec);

}  // namespace glovebridge::model
