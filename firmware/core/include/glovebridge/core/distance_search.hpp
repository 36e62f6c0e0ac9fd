#pragma once
// Step 2a: the distance from S to a motion's trajectory (l_p of eq. 5), an
// exact search over the trajectory's points and segments. prepare_segments()
// derives what the search needs from the points; distance_to_motion() runs it.
// How the search leaves out places that cannot win: docs/FIXED_POINT.md,
// "The distance search".
#include <cstdint>

#include "glovebridge/core/model.hpp"
#include "glovebridge/core/normalise.hpp"

namespace glovebridge::core {

// Fills Motion::segment_length and segment_inverse, narrow, the chunk balls and the coarse points
// from the points. Call after the points change; model::compile() does.
void prepare_segments(Motion& m);

// Shortest Euclidean distance from s to the polyline through m's points, or to
// its nearest point, in Q16 degrees (UINT32_MAX for a motion without points).
std::uint32_t distance_to_motion(const Motion& m, const Sensors& s, MixDistance how);

}  // namespace glovebridge::core
