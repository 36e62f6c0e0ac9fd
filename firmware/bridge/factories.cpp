#include "factories.hpp"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "glovebridge/sim/sim_glove.hpp"
#include "json_sink.hpp"
#include "live_view.hpp"
#ifdef GLOVEBRIDGE_HAVE_WEB
#include "web_sink.hpp"
#endif

#ifdef GLOVEBRIDGE_HAVE_INPUTS
#include "glovebridge/hal/inputs/source_factory.hpp"
#endif
#ifdef GLOVEBRIDGE_HAVE_OUTPUTS
#include "glovebridge/hal/outputs/output_factory.hpp"
#endif

namespace glovebridge::bridge {

#ifdef GLOVEBRIDGE_HAVE_WEB
namespace {
std::unique_ptr<WebSink> web_sink(const hal::Board& board, const std::vector<std::string>& names,
                                  WebServerOptions opt, const WebViewOptions& web) {
  if (!web.listen.empty()) parse_listen(web.listen, opt.host, opt.port);
  if (!web.assets.empty() || opt.assets_dir.empty()) opt.assets_dir = find_web_assets(web.assets);
  opt.board = web.board;
  if (opt.recordings_dir.empty()) opt.recordings_dir = default_recordings_dir();
  return std::make_unique<WebSink>(std::move(opt), names, "glovebridge " + board.name);
}
}  // namespace
#endif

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
  }
  // --fast and --noise concern the simulated glove only; a real glove keeps its options.
  if (entry.type.rfind("sim-", 0) == 0) {
    if (opt.fast) entry.options["realtime"] = "no";
    if (opt.noise_deg >= 0) entry.options["noise_deg"] = std::to_string(opt.noise_deg);
  }
  if (auto s = sim::make_sim_source(entry, model, clock, opt.play_file)) return s;
#ifdef GLOVEBRIDGE_HAVE_INPUTS
  if (auto s = hal::inputs::make_input_source(board, entry)) return s;
#endif
  throw hal::BoardError(entry.where() + ": source type '" + entry.type +
                        "' is not known to this build");
}

std::vector<std::unique_ptr<hal::PoseSink>> make_sinks(const hal::Board& board,
                                                       const model::ModelSpec& model, View view,
                                                       [[maybe_unused]] const hal::Clock& clock,
                                                       [[maybe_unused]] const WebViewOptions& web) {
  std::vector<std::string> names;
  for (const auto& m : model.motions) names.push_back(m.name);
  // A board without a sink would run for ever and show nothing. (--view none
  // on a board with a json sink is a choice: a service that only calibrates.)
  if (board.all("sink").empty() && view != View::web)
    throw hal::BoardError(board.file +
                          ": no sink line: the poses would go nowhere (add one, such as 'sink "
                          "json'; docs/BOARD_FILES.md lists them)");
  std::vector<std::unique_ptr<hal::PoseSink>> sinks;
  const core::HandMask hands = board_hands(board);
  bool have_web = false;
  LiveView* live_view = nullptr;
  std::string web_url;  // for the live view's header
  for (const hal::BoardEntry* e : board.all("sink")) {
    if (e->type == "web") {
#ifdef GLOVEBRIDGE_HAVE_WEB
      have_web = true;
      auto sink = web_sink(board, names, web_options(*e), web);
      web_url = sink->server().url();
      sinks.push_back(std::move(sink));
      continue;
#else
      throw hal::BoardError(e->where() +
                            ": sink web: this build has no web view (it needs "
                            "libmicrohttpd-dev at build time)");
#endif
    }
    if (e->type == "json") {
      e->check_keys({});
      if (view == View::none || view == View::web) continue;
      const bool live = view == View::live || (view == View::automatic && isatty(STDOUT_FILENO));
      if (live) {
        auto view_sink =
            std::make_unique<LiveView>(stdout, names, "glovebridge " + board.name, hands);
        live_view = view_sink.get();
        sinks.push_back(std::move(view_sink));
      } else {
        sinks.push_back(std::make_unique<JsonLinesSink>(stdout, names));
      }
      continue;
    }
#ifdef GLOVEBRIDGE_HAVE_OUTPUTS
    if (auto s = hal::outputs::make_output_sink(*e, clock, hands)) {
      sinks.push_back(std::move(s));
      continue;
    }
#endif
    throw hal::BoardError(e->where() + ": sink type '" + e->type + "' is not known to this build");
  }
  if (live_view && !web_url.empty()) live_view->set_web_url(web_url);
  if (view == View::web && !have_web) {
#ifdef GLOVEBRIDGE_HAVE_WEB
    sinks.push_back(web_sink(board, names, WebServerOptions{}, web));
#else
    (void)have_web;
    throw std::runtime_error(
        "--view web: this build has no web view (it needs libmicrohttpd-dev "
        "at build time)");
#endif
  }
  return sinks;
}

}  // namespace glovebridge::bridge
