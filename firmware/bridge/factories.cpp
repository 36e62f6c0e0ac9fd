#include "factories.hpp"

#include <unistd.h>

#include "glovebridge/hal/inputs/source_factory.hpp"
#include "glovebridge/hal/outputs/output_factory.hpp"
#include "glovebridge/hal/part_registry.hpp"
#include "glovebridge/sim/sim_glove.hpp"

namespace glovebridge::bridge {

namespace {

// What the parts are made with: the board, its gloves, the clock, the model's
// motion names.
hal::PartContext part_context(const hal::Board& board, const model::ModelSpec& model,
                              const hal::Clock& clock) {
  hal::PartContext c;
  c.clock = &clock;
  c.board = &board;
  c.hands = board_hands(board);
  for (const auto& m : model.motions) c.motion_names.push_back(m.name);
  return c;
}

// A `sink web` line, or (null) the one --view web makes when the board has
// none, with --listen / --web-assets over the line's own.
hal::BoardEntry web_entry(const hal::BoardEntry* board_line, const WebViewOptions& web) {
  hal::BoardEntry e;
  if (board_line) {
    e = *board_line;
  } else {
    e.keyword = "sink";
    e.type = "web";
    e.file = "--view web";
  }
  if (!web.listen.empty()) e.options["listen"] = web.listen;
  if (!web.assets.empty()) e.options["assets"] = web.assets;
  return e;
}

}  // namespace

core::HandMask board_hands(const hal::Board& board) {
  core::HandMask m = 0;
  for (const hal::BoardEntry* s : board.sources())
    m = static_cast<core::HandMask>(m | core::hand_bit(hal::source_hand(*s)));
  return m;
}

std::unique_ptr<hal::GloveSource> make_source(const hal::Board& board,
                                              const model::ModelSpec& model,
                                              const hal::Clock& clock, const SourceOptions& opt) {
  return make_source(board, board.source(), model, clock, opt);
}

std::unique_ptr<hal::GloveSource> make_source(const hal::Board& board,
                                              const hal::BoardEntry& source,
                                              const model::ModelSpec& model,
                                              const hal::Clock& clock, const SourceOptions& opt) {
  hal::BoardEntry entry = source;
  if (!opt.play_file.empty()) {
    // --play replaces whatever the board reads with a recording.
    entry.type = "sim-play";
    const auto hand = entry.get("hand");
    entry.options.clear();
    if (hand) entry.options["hand"] = *hand;
    entry.options["file"] = opt.play_file;
  }
  // --fast and --noise concern the simulated glove only; a real glove keeps its options.
  if (entry.type.rfind("sim-", 0) == 0) {
    if (opt.fast) entry.options["realtime"] = "no";
    if (opt.noise_deg >= 0) entry.options["noise_deg"] = std::to_string(opt.noise_deg);
  }
  const auto types = hal::join_parts(sim::source_types(model), hal::inputs::source_types());
  return hal::make_part(types, entry, part_context(board, model, clock));
}

std::vector<std::unique_ptr<hal::PoseSink>> make_sinks(const hal::Board& board,
                                                       const model::ModelSpec& model, View view,
                                                       const hal::Clock& clock,
                                                       const WebViewOptions& web) {
  // A board without a sink would run for ever and show nothing. (--view none
  // on a board with a json sink is a choice: a service that only calibrates.)
  if (board.all("sink").empty() && view != View::web)
    throw hal::BoardError(board.file +
                          ": no sink line: the poses would go nowhere (add one, such as 'sink "
                          "json'; docs/BOARD_FILES.md lists them)");
  hal::PartContext context = part_context(board, model, clock);
  context.actions = web.board;
  const auto& types = hal::outputs::sink_types();
  // Each line's part, the view chosen for a json line: the JSON lines, the live
  // view on a terminal, or none (--view none, and --view web, which shows it).
  std::vector<hal::BoardEntry> parts;
  const hal::BoardEntry* web_line = nullptr;
  for (const hal::BoardEntry* e : board.all("sink")) {
    if (e->type == "web") {
      web_line = e;
      parts.push_back(web_entry(e, web));
      continue;
    }
    if (e->type == "json") {
      if (view == View::none || view == View::web) {
        e->check_keys({});
        continue;
      }
      hal::BoardEntry shown = *e;
      if (view == View::live || (view == View::automatic && isatty(STDOUT_FILENO))) {
        e->check_keys({});
        shown.keyword = "view";
        shown.type = "live";
      }
      parts.push_back(std::move(shown));
      continue;
    }
    parts.push_back(*e);
  }
  if (view == View::web && !web_line) parts.push_back(web_entry(nullptr, web));
  std::vector<std::unique_ptr<hal::PoseSink>> sinks;
  for (const auto& e : parts) sinks.push_back(hal::make_part(types, e, context));
  // A view that shows where the others can be watched (the live view's header).
  for (const auto& s : sinks)
    if (const std::string url = s->view_url(); !url.empty())
      for (auto& other : sinks) other->show_view_url(url);
  return sinks;
}

}  // namespace glovebridge::bridge
