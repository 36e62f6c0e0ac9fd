#pragma once
// The core's fixed-point output as the HAL's pose (degrees as float).
#include "glovebridge/core/output.hpp"
#include "glovebridge/hal/pose.hpp"

namespace glovebridge::bridge {

hal::Pose to_pose(const core::Output& out, std::uint32_t seq, std::uint64_t t_us,
                  std::uint8_t status);

}  // namespace glovebridge::bridge
