#include "glovebridge/model/gesture_config.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/model/eq4.hpp"

namespace glovebridge::model {
namespace {

// validate_gestures() holds the file's values to curls 0..1 and angles within
// +-180 degrees, and the estimator's angles are Q16 already: a value Q16 cannot
// hold is a caller that skipped the validation, refused rather than clipped.
core::Q16 q16(double v) {
  core::Q16 q;
  if (!core::from_double(v, q))
    throw std::invalid_argument("gesture value " + std::to_string(v) +
                                " is outside Q16 (the spec skipped validate_gestures())");
  return q;
}

// Raw counts that eq. 4 turns into S (the inverse of the calibration).
core::Counts counts_for(const Calibration& cal, const std::array<double, kFingers>& s) {
  core::Counts c{};
  for (int f = 0; f < kFingers; ++f) c[f] = eq4_count(cal, f, s[f]);
  return c;
}

// Frames for 2 s at the model's rate: every filter of the natural method settles.
int hold_frames(const ModelSpec& spec) {
  return spec.smooth.enabled ? static_cast<int>(2 * spec.smooth.rate_hz) : 150;
}

std::array<double, kJoints> hold(core::Estimator& est, const Calibration& cal,
                                 const std::array<double, kFingers>& s, int frames) {
  core::Output out{};
  const core::Counts c = counts_for(cal, s);
  for (int i = 0; i < frames; ++i) est.step(c, out);
  std::array<double, kJoints> a{};
  for (int j = 0; j < kJoints; ++j) a[j] = core::to_double(out.angle[j]);
  return a;
}

}  // namespace

HandFrame hand_frame(const ModelSpec& spec, const core::Model& compiled) {
  HandFrame fr;
  for (int j = 0; j < kJoints; ++j) fr.full[j] = core::kDefaultFullCurlDeg[j];
  if (!spec.motions.empty() && (!spec.gestures.has_open || !spec.gestures.has_full)) {
    auto est = std::make_unique<core::Estimator>(compiled);  // on the heap: a host-side helper
    const int n = hold_frames(spec);
    const OpenHand open = open_hand(spec.motions);
    const auto open_angles = hold(*est, spec.calibration, open.pose, n);
    std::array<double, kJoints> most = open_angles;
    for (const auto& m : spec.motions) {
      est->reset();
      hold(*est, spec.calibration, open.pose, n);
      for (const auto& p : m.trajectory) hold(*est, spec.calibration, p, 3);
      const auto end = hold(*est, spec.calibration, m.trajectory.back(), n);
      for (int j = 0; j < kJoints; ++j) most[j] = std::max(most[j], end[j]);
    }
    fr.open = open_angles;
    fr.full = most;
  }
  if (spec.gestures.has_open) fr.open = spec.gestures.open;
  if (spec.gestures.has_full) fr.full = spec.gestures.full;
  for (int j = 0; j < kJoints; ++j)
    if (!spec.gestures.has_full) fr.full[j] = std::max(fr.full[j], fr.open[j] + kMinCurlSpanDeg);
  return fr;
}

core::GestureConfig compile_gestures(const GestureSpec& g, const HandFrame& frame) {
  core::JointAngles open{}, full{};
  for (int j = 0; j < kJoints; ++j) {
    open[j] = q16(frame.open[j]);
    full[j] = q16(frame.full[j]);
  }
  core::GestureThresholds t;
  for (int f = 0; f < kFingers; ++f) {
    t.open_below[f] = q16(g.open_below[f]);
    t.closed_above[f] = q16(g.closed_above[f]);
  }
  t.hysteresis = q16(g.hysteresis);
  t.grab_at = q16(g.grab);
  t.pinch_at = q16(g.pinch);
  t.trigger_at = q16(g.trigger);
  return core::make_gesture_config(t, open, full);
}

core::GestureConfig gesture_config(const ModelSpec& spec, const core::Model& compiled) {
  return compile_gestures(spec.gestures, hand_frame(spec, compiled));
}

}  // namespace glovebridge::model
