#include "glovebridge/core/estimator.hpp"

#include "glovebridge/core/baseline.hpp"
#include "glovebridge/core/distal_coupling.hpp"
#include "glovebridge/core/joint_curves.hpp"
#include "glovebridge/core/motion_mix.hpp"

namespace glovebridge::core {

void Estimator::step(const Counts& counts, Output& out) {
  const Model& m = *model_;
  out.flags = 0;
  if (normalise(m.calibration, counts, out.s)) out.flags |= kFlagInputClamped;

  if (m.method == Method::natural && m.motion_count > 0) {
    run_natural(out);
  } else if constexpr (!kPaperMethods) {
    // A natural-only build (capacity.hpp) has no paper coefficients to run:
    // no joint angles, and no motion. model_gen never builds such a model for it.
    out.angle = {};
    out.motion_count = 0;
    out.ratio = Ratios{};
    out.distance = Distances{};
  } else if (m.method == Method::baseline || m.motion_count == 0) {
    baseline_angles(m, out.s, out.angle);
    out.motion_count = 0;
    out.ratio = Ratios{};
    out.distance = Distances{};
  } else {
    out.motion_count = m.motion_count;
    out.distance = Distances{};
    for (int p = 0; p < m.motion_count; ++p)
      out.distance[p] = distance_to_motion(m.motion[p], out.s, m.distance);
    mix_ratios(out.distance, m.motion_count, out.ratio);
    if (m.clamp_cubics) {
      if (blend_angles(m, out.ratio, out.s, out.angle)) out.flags |= kFlagRangeClamped;
    } else {
      blend_coefficients(m, out.ratio, out.s, out.angle);
    }
    couple_distal(m, out.angle);
  }
  for (const Q16 a : out.angle)
    if (a.raw == kRawMax || a.raw == kRawMin) out.flags |= kFlagAngleSaturated;
}

void Estimator::run_natural(Output& out) {
  const Model& m = *model_;
  if (m.smooth.enabled) smooth_sensors(m.smooth, state_, out.s);
  out.motion_count = m.motion_count;
  out.distance = Distances{};
  for (int p = 0; p < m.motion_count; ++p)
    out.distance[p] = distance_to_motion(m.motion[p], out.s, m.distance);
  if (m.mix.sigma.raw > 0)
    filter_mix(m.mix, out.distance, out.s, m.motion_count, state_, out.ratio);
  else
    mix_ratios(out.distance, m.motion_count, out.ratio);
  if (map_joints(m, out.ratio, out.s, out.angle)) out.flags |= kFlagRangeClamped;
  state_.primed = true;
}

}  // namespace glovebridge::core
