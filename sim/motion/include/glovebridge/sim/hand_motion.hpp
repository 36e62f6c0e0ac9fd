#pragma once
// Hand motion for the simulated glove: something that gives the 15 joint
// angles at a time. Either a synthetic cycle through the key motions or a
// recording in the joint CSV format, played back in time.
#include <memory>
#include <string>
#include <vector>

#include "glovebridge/model/model_spec.hpp"
#include "glovebridge/sim/joint_csv.hpp"

namespace glovebridge::sim {

class HandMotion {
 public:
  virtual ~HandMotion() = default;
  // Joint angles at `t` seconds from the start; false once a finite motion is over.
  virtual bool at(double t, JointVector& joints) const = 0;
  // The key motion being performed at `t`, when known ("" otherwise).
  virtual std::string label(double t) const = 0;
};

// Open hand -> grip -> open -> pinch -> open -> clamp -> open ..., forever. Each
// grasp takes `period_s` (closing half, opening half) with smooth easing; the
// completed poses are hand-made, anatomically plausible flexions.
std::unique_ptr<HandMotion> make_synthetic_cycle(double period_s = 2.0);

// The model's own motions in turn, one per period: the sensors follow each
// motion's reference trajectory out and back (model_cycle.cpp). The label is
// the motion's name. `sim-synthetic cycle=model`, the desktop simulator's default.
std::unique_ptr<HandMotion> make_model_cycle(const model::ModelSpec& spec, double period_s = 3.0);

// Plays every trial of a recording one after another, linearly interpolated
// in time (recordings are sampled irregularly), then ends.
std::unique_ptr<HandMotion> make_recording_player(Recording rec);

}  // namespace glovebridge::sim
