// The bare-metal link test: the estimator core with a model in flash, linked
// for a Cortex-M4F with newlib-nano and no system calls. Nothing here can run
// on this machine; the image exists to prove the core links freestanding and to
// measure it (arm-none-eabi-size, docs/PERFORMANCE.md). The same cases run for
// real in the hosted build of this folder (main_hosted.cpp).
#include "check_cases.hpp"

namespace {
// volatile: the result must be stored, so the step cannot be optimised away.
volatile int g_mismatches = -1;
}  // namespace

int main() {
  glovebridge::core::Estimator estimator(glovebridge::mcu::kModel);
  g_mismatches = glovebridge::mcu::count_mismatches(estimator);
  for (;;) {
  }
}
