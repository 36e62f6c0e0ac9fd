#pragma once
// Turns board entries into a glove source and pose sinks: one loop over the
// registry of parts (hal/part_registry.hpp: the simulator's and the Linux
// inputs' sources, hal/outputs' sinks and views), each made with the clock,
// the board's hands and the model's motion names; a type no part knows is
// refused with the board file's line.
#include <memory>
#include <string>
#include <vector>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/board_actions.hpp"
#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/glove_source.hpp"
#include "glovebridge/hal/pose_sink.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::bridge {

struct SourceOptions {
  std::string play_file;  // --play: a recording instead of the board's source
  bool fast = false;      // simulated sources: no real-time pacing
  double noise_deg = -1;  // simulated sources: override the board's noise (>= 0)
};

// The source of one board `source` line (one hand's glove).
std::unique_ptr<hal::GloveSource> make_source(const hal::Board& board,
                                              const hal::BoardEntry& source,
                                              const model::ModelSpec& model,
                                              const hal::Clock& clock, const SourceOptions& opt);
// The board's first (on a one-glove board, only) source.
std::unique_ptr<hal::GloveSource> make_source(const hal::Board& board,
                                              const model::ModelSpec& model,
                                              const hal::Clock& clock, const SourceOptions& opt);

// The hands the board has gloves for.
core::HandMask board_hands(const hal::Board& board);

enum class View { automatic, json, live, none, web };

// --view web: the board's `json` sink gives way to a web sink (docs/WEB_VIEW.md);
// `listen` (HOST:PORT) and `assets` override the defaults or a board's `sink web`.
// `board`: the calibration the board's page may run (main.cpp's BoardIo).
struct WebViewOptions {
  std::string listen;
  std::string assets;
  std::shared_ptr<hal::BoardActions> board;
};

std::vector<std::unique_ptr<hal::PoseSink>> make_sinks(const hal::Board& board,
                                                       const model::ModelSpec& model, View view,
                                                       const hal::Clock& clock,
                                                       const WebViewOptions& web = {});

}  // namespace glovebridge::bridge
