#pragma once
// Fitting the natural method (docs/ACCURACY.md, "The natural method"): per-motion
// affine maps from all five readings to every joint, shrunk toward one pooled
// map (ridge), the motion trajectories (the user's own when a calibration
// recording is given), anatomical joint ranges, the motion filter and the
// 1-euro smoothing of S.
#include <vector>

#include "glovebridge/fitting/dataset.hpp"
#include "glovebridge/fitting/fit.hpp"
#include "glovebridge/fitting/sensor_recording.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::fitting {

struct NaturalOptions {
  // Ridge strengths, as a multiple of the sample count, on the weights of S in
  // units of 100 degrees (the bias is not penalised).
  double lambda_pool = 0.1;      // the pooled map, toward the prior below (or zero)
  double lambda_personal = 0.1;  // a personal pooled map, toward the population's
  double lambda_motion = 0.1;    // each motion's map, toward the pooled one
  // The anatomical prior of the pooled map, when >= 0: lambda_pool pulls it
  // toward the equal split of each sensor (finger MCP = PIP = S / 2, thumb
  // MCP = IP = S / 2) with DIP = prior_dip * PIP (2/3: the paper's eq. 3, the
  // anatomical coupling) and thumb CMC at zero; < 0: toward zero (before issue
  // 15). What one lab's glove says about how S splits and how large DIP reads
  // is then a departure from anatomy that the data must pay for; the strength
  // 0.1 is leave-one-subject-out's best on west-hogan-r2g (docs/ACCURACY.md,
  // "Across labs").
  double prior_dip = 2.0 / 3.0;
  // The pooled map's bias (each joint's angle at S = 0) pulled toward zero by
  // this (in units of (100 degrees)^2 per sample), and each motion's toward
  // the pooled one by lambda_motion; 0: the bias is not penalised. A bias is
  // where one lab's glove puts the joint's zero.
  double lambda_bias = 0.0;
  // A population model's maps moved this fraction (0..1) of the way to the
  // anatomical prior after the fit, on every joint a sensor covers (all but
  // thumb CMC, which no sensor sees and anatomy puts nowhere in particular),
  // weights and bias (the prior's bias is 0). The ridge above only shrinks
  // what the data leaves uncertain; one lab's split of S and its joints'
  // zeros are certain in that lab and still do not carry to another glove
  // (docs/ACCURACY.md, "Across labs"). A personal model is not moved: its own
  // recordings are the user's split. 0.85 (issue 28): fitted on west-hogan-r2g,
  // the blend in steps of 0.05 with the least mean 14-joint error on the two
  // sources it was not fitted on (graspdb14, another lab's CyberGlove, and
  // manipnet-mocap, optical markers read by the BVH reader); each source
  // alone would choose 0.75 or 0.95, and either choice meets issue 28's bound
  // on the other (docs/ACCURACY.md, "Off the training lab"). 0.2 before,
  // chosen on west-hogan-r2g alone.
  double prior_blend = 0.85;
  double range_margin_deg = 5.0;  // beyond the 0.5 / 99.5 percentiles of the fitted angles
  // With motion variants ("harness/tied", model::key_motion): false fits one
  // map per key motion (every variant of it shares the map), true one per
  // variant. Without variants the two are the same.
  bool variant_maps = false;
  // Square terms (S / 100)^2 in the joint maps of a personal model (one fitted
  // on the user's own recordings with joints); a population model stays affine.
  bool squares = true;
  // The motion filter of a model from other people's recordings (a new user)
  // and of a personal model: sigma 200 and 100 degrees, stay 0.9999, the
  // open-hand reset at 0.15 of the grasp's extent. What nested cross-validation
  // chose most often (docs/ACCURACY.md, "How the settings were chosen"): for a
  // new user sigma 200 in 7 of 7 folds by dominance since the variants restart
  // with their key motion's weight (issue 15; 400 before it); a personal
  // model's own maps are better, so its blend is softer.
  model::MixFilter mix{200.0, 0.9999, 0.15};
  model::MixFilter personal_mix{100.0, 0.9999, 0.15};
  const model::MixFilter& mix_for(bool personal) const { return personal ? personal_mix : mix; }
  model::Smoothing smooth{true, 75.0, 1.0, 0.2, 1.0};
};

// The anatomical limits every fitted range is cut to (degrees, flexion
// positive), flat joint order; docs/ACCURACY.md gives their source.
extern const std::array<double, model::kJoints> kAnatomicalMin;
extern const std::array<double, model::kJoints> kAnatomicalMax;

// population: other people's recordings (joints known). personal: the user's
// own recordings with joints (a personal model; may be empty). calibration:
// the user's own readings of the key motions (a capture, or a trial's
// simulated readings), for the trajectories (may be empty).
// The cubics, eq. 3 and eqs. 1-3 are fitted too (fit_model on the personal
// recordings when given, else the population), so `paper` and `baseline` run
// from the same model.
model::ModelSpec fit_natural(const std::vector<TrialData>& population,
                             const std::vector<TrialData>& personal,
                             const std::vector<SensorRecording>& calibration, const FitOptions& fit,
                             const NaturalOptions& options);

}  // namespace glovebridge::fitting
