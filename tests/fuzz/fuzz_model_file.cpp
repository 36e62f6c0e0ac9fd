// libFuzzer target: the model file parser and the compile step the bridge runs
// on what it loads. Either refuses with ModelFileError or yields a spec; a
// spec the parser accepts must compile or be refused, never crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "glovebridge/model/compile.hpp"
#include "glovebridge/model/model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto spec = glovebridge::model::parse_model(text, "fuzz.gbm");
    (void)glovebridge::model::compile(spec);
  } catch (const glovebridge::model::ModelFileError&) {
  }
  return 0;
}
