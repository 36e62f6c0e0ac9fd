#pragma once
// Compile-time capacities of the core. A microcontroller build may shrink them
// (-DGLOVEBRIDGE_MAX_MOTIONS=3 -DGLOVEBRIDGE_MAX_POINTS=32) to fit its RAM.
#ifndef GLOVEBRIDGE_MAX_MOTIONS
#define GLOVEBRIDGE_MAX_MOTIONS 8
#endif
#ifndef GLOVEBRIDGE_MAX_POINTS
#define GLOVEBRIDGE_MAX_POINTS 64
#endif
// Square terms in the natural method's joint maps (personal models fit them).
// A microcontroller build without the flash for them sets 0; a model that has
// them is then refused by model::compile.
// Joint maps: a motion's variants share its map (the natural method fits one
// per key motion), and model::compile stores each distinct map once, so a
// model holds at most as many maps as motions and often fewer. The
// microcontroller build, short of flash, sets fewer (firmware/mcu).
#ifndef GLOVEBRIDGE_MAX_MAPS
#define GLOVEBRIDGE_MAX_MAPS GLOVEBRIDGE_MAX_MOTIONS
#endif
#ifndef GLOVEBRIDGE_MAP_SQUARES
#define GLOVEBRIDGE_MAP_SQUARES 1
#endif
// The paper's methods (mixed: eqs. 4-8 with eq. 3; baseline: eqs. 1-3). A
// build that only runs natural models (the microcontroller's, where the
// cubics, eq. 3's and eqs. 1-3's coefficients would take flash that is never
// read) sets 0: the model then has no room for them and Estimator::step runs
// the natural method alone (model_gen refuses other models for such a build).
#ifndef GLOVEBRIDGE_PAPER_METHODS
#define GLOVEBRIDGE_PAPER_METHODS 1
#endif

namespace glovebridge::core {

inline constexpr int kFingers = 5;  // thumb, index, middle, ring, little
inline constexpr int kSlots = 3;    // per finger: joint 3, joint 2, joint 1 (CSV order)
inline constexpr int kJoints = kFingers * kSlots;
inline constexpr int kCubicSlots = 2;  // cubics drive slots 0 (joint 3) and 1 (joint 2)
inline constexpr int kMaxMotions = GLOVEBRIDGE_MAX_MOTIONS;
inline constexpr int kMaxPoints = GLOVEBRIDGE_MAX_POINTS;
inline constexpr int kMaxMaps = GLOVEBRIDGE_MAX_MAPS;
inline constexpr int kMaxCount = 4095;  // raw sensor values are 12-bit
inline constexpr bool kMapSquares = GLOVEBRIDGE_MAP_SQUARES != 0;
inline constexpr bool kPaperMethods = GLOVEBRIDGE_PAPER_METHODS != 0;
// The fingers that have paper-method coefficients: all, or none in a
// natural-only build (zero-length arrays there).
inline constexpr int kPaperFingers = kPaperMethods ? kFingers : 0;

static_assert(kMaxMotions >= 1 && kMaxMotions <= 16, "motions: 1..16");
static_assert(kMaxMaps >= 1 && kMaxMaps <= kMaxMotions, "maps: 1..motions");
static_assert(kMaxPoints >= 2 && kMaxPoints <= 256, "trajectory points: 2..256");

}  // namespace glovebridge::core
