#include "glovebridge/model/default_model.hpp"

#include <cstdlib>
#include <iostream>

#include "glovebridge/model/model_file.hpp"

namespace glovebridge::model {

// Generated at build time from firmware/model/default/default.gbm.
extern const char kDefaultModelText[];

const char* default_model_text() { return kDefaultModelText; }

const ModelSpec& default_model() {
  // Parsed once; the shipped file is checked by a unit test, so a failure here
  // means a broken build, which must not run with a half-read model.
  static const ModelSpec spec = [] {
    try {
      return parse_model(kDefaultModelText, "default.gbm (compiled in)");
    } catch (const ModelFileError& e) {
      std::cerr << "glovebridge: the compiled-in model is broken: " << e.what() << "\n";
      std::abort();
    }
  }();
  return spec;
}

}  // namespace glovebridge::model
