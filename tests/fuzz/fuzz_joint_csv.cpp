// libFuzzer target: the joint CSV reader (recordings for fit, eval, --play).
#include <cstddef>
#include <cstdint>
#include <string>

#include "glovebridge/sim/joint_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)glovebridge::sim::parse_joint_csv(text, "S1_fuzz.csv");
  } catch (const glovebridge::sim::RecordingError&) {
  }
  return 0;
}
