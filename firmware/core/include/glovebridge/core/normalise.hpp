#pragma once
// Step 1 of the pipeline: eq. 4, raw 12-bit counts to the normalised sensor output S.
#include <array>
#include <cstdint>

#include "glovebridge/core/model.hpp"

namespace glovebridge::core {

using Counts = std::array<std::uint16_t, kFingers>;
using Sensors = std::array<Q16, kFingers>;

// Returns true when a count or an S had to be clamped.
bool normalise(const Calibration& cal, const Counts& counts, Sensors& s);

}  // namespace glovebridge::core
