// glovebridge: reads a glove, estimates 15 joint angles, emits them.
// The board file says which glove and which outputs; see --help.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "board_io.hpp"
#include "factories.hpp"
#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/cli_range.hpp"
#include "glovebridge/hal/clock.hpp"
#include "hand_run.hpp"
#include "method_option.hpp"
#include "service_notifier.hpp"
#include "source_hub.hpp"
#include "terminal_watch.hpp"
#ifdef GLOVEBRIDGE_HAVE_WEB
#include "web_actions.hpp"
#endif

namespace {

volatile std::sig_atomic_t g_stop = 0;
volatile std::sig_atomic_t g_reload = 0;

void on_stop(int) { g_stop = 1; }
void on_reload(int) { g_reload = 1; }

const char* kDescription =
    "glovebridge: turns a 5-sensor data glove's readings into 15 natural joint angles\n"
    "(the motion-mix method of Hamaguchi and Funahashi) and sends them to the sinks\n"
    "named in the board file: JSON lines on stdout (a live view on a terminal),\n"
    "a USB-HID joint-angle device, CAN, OpenGloves.\n\n"
    "Examples:\n"
    "  glovebridge --board boards/sim.board                 simulated glove, default model\n"
    "  glovebridge --board boards/sim.board --play rec.csv  replay a joint recording\n"
    "  glovebridge --board boards/rpi4.board --model my.gbm a 5DT glove over USB\n"
    "  glovebridge --board boards/sim-two-hands.board       two gloves, one bridge\n\n"
    "Signals: SIGINT/SIGTERM stop; SIGHUP reloads the model file (a bad file is\n"
    "refused and the model in use stays), or stops when the terminal hung up.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace glovebridge;
  CLI::App app{kDescription, "glovebridge"};
  std::string board_path, play, method = "default", view_name = "auto";
  bridge::ModelChoice models;
  long frames = 0;
  bool fast = false, stats = false;
  double noise = -1;
  app.add_option("--board", board_path, "Board file (boards/*.board): glove sources and sinks")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--model", models.any,
                 "Model file (glovectl fit) of every hand; default: the board's 'set model=', "
                 "else the compiled-in model");
  app.add_option("--left-model", models.left,
                 "Model file of the left hand (a two-glove board; default: --model, the "
                 "board's 'set left_model=')");
  app.add_option("--right-model", models.right,
                 "Model file of the right hand (default: --model, the board's 'set "
                 "right_model=')");
  app.add_option("--play", play, "Play a joint CSV recording through the simulated glove")
      ->check(CLI::ExistingFile);
  app.add_option("--method", method, "default | paper | paper-points | baseline")
      ->check(CLI::IsMember(bridge::method_names()));
  app.add_option("--frames", frames,
                 "Stop after this many poses of each hand (0 = run until stopped)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--fast", fast, "Simulated glove: produce frames as fast as they are read");
  app.add_option("--noise", noise, "Simulated glove: sensor noise in degrees (overrides board)")
      ->check(hal::finite_in(0, 90));  // the board's noise_deg range
  app.add_option("--view", view_name,
                 "auto (live view on a terminal, else JSON) | json | live | none | web (a 3-D "
                 "hand in the browser, docs/WEB_VIEW.md)")
      ->check(CLI::IsMember({"auto", "json", "live", "none", "web"}));
  bridge::WebViewOptions web;
  app.add_option("--listen", web.listen,
                 "Web view address HOST:PORT (default 127.0.0.1:8075: this machine only; "
                 "0.0.0.0:PORT shows the hand to the whole network)");
  app.add_option("--web-assets", web.assets,
                 "Web view: folder with page/ and node_modules/three (default: found by itself)");
  app.add_flag("--stats", stats, "Print source, sink and pipeline counters to stderr at exit");
  CLI11_PARSE(app, argc, argv);

  try {
    const hal::Board board = hal::load_board(board_path);
    const auto source_lines = board.sources();
    const bool two_hands = source_lines.size() > 1;
    // Declared before the hands: their sources and sinks keep a reference to
    // the clock, and a two-glove board's sources are the hub's queues.
    hal::MonotonicClock clock;
    std::unique_ptr<bridge::SourceHub> hub;
    // One HandRun per glove, in the board's order; the first one's model names
    // the motions in the sinks, and its glove is the one the views draw.
    std::vector<std::unique_ptr<bridge::HandRun>> hands;
    for (const hal::BoardEntry* line : source_lines) {
      const core::Hand hand = hal::source_hand(*line);
      std::string where;
      const std::string path = bridge::model_path_for(board, hand, models, &where);
      hands.push_back(std::make_unique<bridge::HandRun>(hand, path, method, two_hands, where));
    }

    bridge::SourceOptions sopt{play, fast, noise};
    std::vector<std::unique_ptr<hal::GloveSource>> sources;
    for (std::size_t i = 0; i < hands.size(); ++i)
      sources.push_back(
          bridge::make_source(board, *source_lines[i], hands[i]->running(), clock, sopt));
    // Two gloves: each is read on its own thread (source_hub.hpp), so one that
    // is unplugged never holds up the other. One glove: read in the loop.
    if (two_hands) {
      hub = std::make_unique<bridge::SourceHub>(std::move(sources));
      for (std::size_t i = 0; i < hands.size(); ++i) hands[i]->start(hub->take_source(i));
    } else {
      hands[0]->start(std::move(sources[0]));
    }
    bridge::HandRun& first = *hands[0];
    const bridge::View view = view_name == "json"   ? bridge::View::json
                              : view_name == "live" ? bridge::View::live
                              : view_name == "none" ? bridge::View::none
                              : view_name == "web"  ? bridge::View::web
                                                    : bridge::View::automatic;
#ifdef GLOVEBRIDGE_HAVE_WEB
    // The board's page runs the button's calibration too (web_actions.hpp).
    auto page = std::make_shared<bridge::BoardActions>();
    web.board = page;
#endif
    for (auto& s : bridge::make_sinks(board, first.running(), view, clock, web)) {
      std::shared_ptr<hal::PoseSink> shared(std::move(s));
      for (auto& h : hands) h->pipe().add_sink(shared);
    }
    // The button's calibration captures each hand's running motions.
    bridge::BoardIo io(board, [&hands](int h) {
      std::vector<std::string> names;
      for (const auto& m : hands[static_cast<std::size_t>(h)]->running().motions)
        names.push_back(m.name);
      return names;
    });
    // The handlers and the terminal's first look before the first word: whoever
    // reads "board ..." may signal or hang up at once; a SIGHUP before on_reload
    // killed the bridge, and a hang-up before the TerminalWatch looked was taken
    // for a reload (both seen in TerminalWatch.* under load).
    const bridge::TerminalWatch terminal;
    std::signal(SIGINT, on_stop);
    std::signal(SIGTERM, on_stop);
    std::signal(SIGHUP, on_reload);
    std::signal(SIGPIPE, SIG_IGN);
    for (const auto& h : hands) {
      std::cerr << "glovebridge: board " << board.name << ", " << h->label()
                << "source: " << h->pipe().source().describe() << ", model: "
                << (h->use_default() ? "compiled-in " + h->running().name : h->model_path())
                << ", method: " << method << "\n";
    }

    if (hub) hub->start();
    // Under systemd (Type=notify): ready now, then pinged from every turn of the
    // loop below, so a loop that stops turning is restarted by the watchdog.
    bridge::ServiceNotifier notifier;
    notifier.ready("streaming from " + first.pipe().source().describe());
    auto enough = [&] {
      if (frames == 0) return false;
      for (const auto& h : hands)
        if (!h->ended && static_cast<long>(h->pipe().stats().poses) < frames) return false;
      return true;
    };
    const int timeout_ms = io.has_button() || io.has_led() ? 20 : 100;
    std::vector<bridge::AppliedCalibration> applied;  // the last calibration, as applied
    while (!g_stop && !enough()) {
      if (g_reload) {
        g_reload = 0;
        if (terminal.hung_up()) {
          std::cerr << "glovebridge: the terminal hung up; stopping\n";
          break;
        }
        for (auto& h : hands) h->request_reload();
      }
      for (auto& h : hands) h->poll_reload(std::cerr);
      for (auto& h : hands)
        h->pipe().set_extra_status(io.calibrating() ? hal::kStatusCalibrating : 0);
      if (!hub) {
        if (!first.pipe().turn(timeout_ms)) break;
      } else {
        hub->wait(timeout_ms);
        bool any_left = false;
        for (auto& h : hands) {
          if (!h->ended && !h->pipe().turn(0)) h->ended = true;
          any_left = any_left || !h->ended;
        }
        if (!any_left) break;
      }
      notifier.loop_alive(clock.now_us());
      for (auto& h : hands) h->after_turn();
      if (first.pipe().all_sinks_closed()) {
        // `| head -1` exited, or the terminal was closed: nobody reads any more.
        std::cerr << "glovebridge: every output is closed; stopping\n";
        break;
      }
      // The button calibrates every hand at once (board_io.hpp).
      bridge::BoardIo::Frames turn_frames{};
      bool all_ok = true;
      for (std::size_t i = 0; i < hands.size(); ++i) {
        turn_frames[i] = hands[i]->pipe().turn_frame();
        all_ok = all_ok && hands[i]->pipe().source_ok();
      }
#ifdef GLOVEBRIDGE_HAVE_WEB
      bridge::run_page_requests(*page, io, clock.now_us());
#endif
      const auto cals = io.turn(turn_frames, all_ok, clock.now_us());
      if (cals[0] || cals[1]) applied.clear();
      for (std::size_t i = 0; i < hands.size(); ++i) {
        if (!cals[i]) continue;
        std::ostringstream said;  // also for the page: stored where, or refused and why
        hands[i]->apply_calibration(cals[i]->cal, cals[i]->motions, said);
        std::cerr << said.str();
        std::string line = said.str();
        while (!line.empty() && line.back() == '\n') line.pop_back();
        if (line.starts_with("glovebridge: ")) line.erase(0, 13);
        applied.push_back({core::hand_name(hands[i]->hand()), cals[i]->cal, line});
      }
#ifdef GLOVEBRIDGE_HAVE_WEB
      page->publish(bridge::calibration_state_json(io.state(), applied), io.calibrating());
#endif
    }
    notifier.stopping();
    if (stats) {
      for (const auto& h : hands) {
        const auto s = h->pipe().source().stats();
        std::cerr << "source" << (two_hands ? std::string(" ") + core::hand_name(h->hand()) : "")
                  << ": frames " << s.frames << ", malformed " << s.malformed << ", resyncs "
                  << s.resyncs << ", losses " << s.losses << "\n";
      }
      for (const auto& k : first.pipe().sinks()) {
        const auto ks = k->stats();
        std::cerr << "sink " << k->describe() << ": sent " << ks.sent << ", dropped " << ks.dropped
                  << ", errors " << ks.errors << "\n";
      }
      for (const auto& h : hands) {
        const auto& p = h->pipe().stats();
        std::cerr << "pipeline" << (two_hands ? std::string(" ") + core::hand_name(h->hand()) : "")
                  << ": poses " << p.poses << ", timeouts " << p.timeouts << ", model reloads "
                  << p.model_reloads << ", refused " << p.model_refusals << "\n";
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "glovebridge: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
