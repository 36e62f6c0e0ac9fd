#pragma once
// The microcontroller build's capacities, written once. firmware/mcu/CMakeLists.txt
// reads these lines and passes them to every translation unit as
// GLOVEBRIDGE_MAX_MOTIONS / _MAX_MAPS / _MAX_POINTS / _MAP_SQUARES /
// _SQRT_TABLE_BITS / _PAPER_METHODS
// (core/capacity.hpp);
// model_gen sizes the model from them; mcu_model.hpp checks the core agrees.
// Five motions and four joint maps: the shipped default model has five
// trajectories (one per object) of four key motions, whose variants share
// their key motion's map (PROVENANCE.md).
#define GLOVEBRIDGE_MCU_MAX_MOTIONS 5
#define GLOVEBRIDGE_MCU_MAX_MAPS 4
#define GLOVEBRIDGE_MCU_MAX_POINTS 32
#define GLOVEBRIDGE_MCU_MAP_SQUARES 0
// The integer roots' start table: 64 entries, not 256 (core/int_math.hpp):
// 384 bytes of flash for slightly looser search bounds, the same results.
#define GLOVEBRIDGE_MCU_SQRT_TABLE_BITS 6
// The shipped model is a natural one: the paper's cubics and coefficients
// would take about 1 KiB of flash and their code 1.3 KiB, never run. Set 1 to
// build the image for a paper (mixed or baseline) model.
#define GLOVEBRIDGE_MCU_PAPER_METHODS 0
