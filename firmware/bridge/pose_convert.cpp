#include "pose_convert.hpp"

namespace glovebridge::bridge {

hal::Pose to_pose(const core::Output& out, std::uint32_t seq, std::uint64_t t_us,
                  std::uint8_t status) {
  hal::Pose p;
  p.seq = seq;
  p.t_us = t_us;
  for (int j = 0; j < hal::kJoints; ++j)
    p.angle_deg[j] = static_cast<float>(core::to_double(out.angle[j]));
  const int n = out.motion_count < hal::kMaxMotionsOut ? out.motion_count : hal::kMaxMotionsOut;
  for (int m = 0; m < n; ++m) p.ratio[m] = static_cast<float>(core::to_double(out.ratio[m]));
  p.motion_count = static_cast<std::uint8_t>(n);
  p.status = status;
  if (out.flags != 0) p.status |= hal::kStatusClamped;
  return p;
}

}  // namespace glovebridge::bridge
