// The same check as main_baremetal.cpp, for a build with an OS (the host, or
// ARM Linux under qemu): the microcontroller capacities and the generated
// flash model must give the host core's outputs bit for bit.
#include <cstdio>

#include "check_cases.hpp"

int main() {
  glovebridge::core::Estimator estimator(glovebridge::mcu::kModel);
  const int bad = glovebridge::mcu::count_mismatches(estimator);
  std::printf(
      "mcu model check: %d cases, %d mismatching values; sizeof(Model) = %zu, "
      "sizeof(Output) = %zu bytes\n",
      glovebridge::mcu::kCaseCount, bad, sizeof(glovebridge::core::Model),
      sizeof(glovebridge::core::Output));
  return bad == 0 ? 0 : 1;
}
