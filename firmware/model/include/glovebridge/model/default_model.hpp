#pragma once
// The model compiled into every binary, so the simulator and a fresh board run
// with no file at all. Its provenance is in firmware/model/default/PROVENANCE.md.
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::model {

const ModelSpec& default_model();
// The text of the default model file as shipped (a model file, checksum included).
const char* default_model_text();

}  // namespace glovebridge::model
