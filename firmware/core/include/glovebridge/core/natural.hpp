#pragma once
// The natural method's steps, in the order the Estimator runs them, each
// with its own header: smooth S (smoothing.hpp), filter the motion mix over
// time (mix_filter.hpp), map S to every joint per motion (joint_map.hpp) and
// hold each joint in its range (anatomical_clamp.hpp, inside the maps' loop).
// The first two carry state from frame to frame (natural_state.hpp).
#include "glovebridge/core/anatomical_clamp.hpp"
#include "glovebridge/core/joint_map.hpp"
#include "glovebridge/core/mix_filter.hpp"
#include "glovebridge/core/natural_state.hpp"
#include "glovebridge/core/smoothing.hpp"
