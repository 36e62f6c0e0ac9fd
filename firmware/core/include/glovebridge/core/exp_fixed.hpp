#pragma once
// e^-x in fixed point, for the natural method's motion likelihoods. No float:
// e^-x = 2^-(x log2 e), the integer part of the exponent is a shift and the
// fraction comes from a 129-entry table of 2^-k/128 with linear interpolation.
// Error below 5e-6 relative (interpolation) plus Q30 rounding (docs/FIXED_POINT.md).
#include <cstdint>

namespace glovebridge::core {

// x >= 0 in Q16 (0 .. 65535.99); the result in Q30, 2^30 = 1 at x = 0, 0 once
// e^-x is below half an LSB (x > 21.5). Q30 because the motion filter
// multiplies likelihoods frame after frame: Q16's 1e-4 relative step at
// e^-2 would add up over the filter's memory of ~100 frames.
std::uint32_t exp_neg_q30(std::uint32_t x_q16);

}  // namespace glovebridge::core
