// glovebridge: reads a glove, estimates 15 joint angles, emits them.
// The board file says which glove and which outputs; see --help.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "board_io.hpp"
#include "factories.hpp"
#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/cli_range.hpp"
#include "glovebridge/hal/clock.hpp"
#include "hand_run.hpp"
#include "method_option.hpp"
#include "page_requests.hpp"
#include "service_notifier.hpp"
#include "source_hub.hpp"
#include "terminal_watch.hpp"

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

// What the command line says.
struct Options {
  std::string board_path, play, method = "default", view_name = "auto";
  glovebridge::bridge::ModelChoice models;
  long frames = 0;
  bool fast = false, stats = false;
  double noise = -1;
  glovebridge::bridge::WebViewOptions web;
};

void add_options(CLI::App& app, Options& o) {
  using namespace glovebridge;
  app.add_option("--board", o.board_path, "Board file (boards/*.board): glove sources and sinks")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--model", o.models.any,
                 "Model file (glovectl fit) of every hand; default: the board's 'set model=', "
                 "else the compiled-in model");
  app.add_option("--left-model", o.models.left,
                 "Model file of the left hand (a two-glove board; default: --model, the "
                 "board's 'set left_model=')");
  app.add_option("--right-model", o.models.right,
                 "Model file of the right hand (default: --model, the board's 'set "
                 "right_model=')");
  app.add_option("--play", o.play, "Play a joint CSV recording through the simulated glove")
      ->check(CLI::ExistingFile);
  app.add_option("--method", o.method, "default | paper | paper-points | baseline")
      ->check(CLI::IsMember(bridge::method_names()));
  app.add_option("--frames", o.frames,
                 "Stop after this many poses of each hand (0 = run until stopped)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--fast", o.fast, "Simulated glove: produce frames as fast as they are read");
  app.add_option("--noise", o.noise, "Simulated glove: sensor noise in degrees (overrides board)")
      ->check(hal::finite_in(0, 90));  // the board's noise_deg range
  app.add_option("--view", o.view_name,
                 "auto (live view on a terminal, else JSON) | json | live | none | web (a 3-D "
                 "hand in the browser, docs/WEB_VIEW.md)")
      ->check(CLI::IsMember({"auto", "json", "live", "none", "web"}));
  app.add_option("--listen", o.web.listen,
                 "Web view address HOST:PORT (default 127.0.0.1:8075: this machine only; "
                 "0.0.0.0:PORT shows the hand to the whole network)");
  app.add_option("--web-assets", o.web.assets,
                 "Web view: folder with page/ and node_modules/three (default: found by itself)");
  app.add_flag("--stats", o.stats, "Print source, sink and pipeline counters to stderr at exit");
}

glovebridge::bridge::View view_of(const std::string& name) {
  using glovebridge::bridge::View;
  return name == "json"   ? View::json
         : name == "live" ? View::live
         : name == "none" ? View::none
         : name == "web"  ? View::web
                          : View::automatic;
}

// The board's gloves, one HandRun each in the board's order; a two-glove
// board's sources are the hub's queues (members in this order: the hands go
// before the hub).
struct Hands {
  std::unique_ptr<glovebridge::bridge::SourceHub> hub;
  std::vector<std::unique_ptr<glovebridge::bridge::HandRun>> runs;
  bool two = false;
  glovebridge::bridge::HandRun& first() { return *runs[0]; }
};

// Opens every hand's model and source (the sources keep `clock`).
void open_hands(const glovebridge::hal::Board& board, const Options& o,
                const glovebridge::hal::Clock& clock, Hands& hands) {
  using namespace glovebridge;
  const auto source_lines = board.sources();
  hands.two = source_lines.size() > 1;
  for (const hal::BoardEntry* line : source_lines) {
    const core::Hand hand = hal::source_hand(*line);
    std::string where;
    const std::string path = bridge::model_path_for(board, hand, o.models, &where);
    hands.runs.push_back(std::make_unique<bridge::HandRun>(hand, path, o.method, hands.two, where));
  }
  bridge::SourceOptions sopt{o.play, o.fast, o.noise};
  std::vector<std::unique_ptr<hal::GloveSource>> sources;
  for (std::size_t i = 0; i < hands.runs.size(); ++i)
    sources.push_back(
        bridge::make_source(board, *source_lines[i], hands.runs[i]->running(), clock, sopt));
  // Two gloves: each is read on its own thread (source_hub.hpp), so one that
  // is unplugged never holds up the other. One glove: read in the loop.
  if (hands.two) {
    hands.hub = std::make_unique<bridge::SourceHub>(std::move(sources));
    for (std::size_t i = 0; i < hands.runs.size(); ++i)
      hands.runs[i]->start(hands.hub->take_source(i));
  } else {
    hands.runs[0]->start(std::move(sources[0]));
  }
}

// One turn of every hand; false once the bridge should stop (the sources
// ended, or nobody reads any more).
bool turn_hands(Hands& hands, int timeout_ms) {
  if (!hands.hub) {
    if (!hands.first().pipe().turn(timeout_ms)) return false;
  } else {
    hands.hub->wait(timeout_ms);
    bool any_left = false;
    for (auto& h : hands.runs) {
      if (!h->ended && !h->pipe().turn(0)) h->ended = true;
      any_left = any_left || !h->ended;
    }
    if (!any_left) return false;
  }
  return true;
}

// The button, and the board's page (page_requests.hpp), calibrate every hand
// at once (board_io.hpp). `applied`: the last calibration as applied, for the
// page to show.
void turn_board_io(Hands& hands, glovebridge::bridge::BoardIo& io,
                   glovebridge::hal::BoardActions& page,
                   std::vector<glovebridge::bridge::AppliedCalibration>& applied,
                   std::uint64_t now_us) {
  using namespace glovebridge;
  bridge::BoardIo::Frames turn_frames{};
  bool all_ok = true;
  for (std::size_t i = 0; i < hands.runs.size(); ++i) {
    turn_frames[i] = hands.runs[i]->pipe().turn_frame();
    all_ok = all_ok && hands.runs[i]->pipe().source_ok();
  }
  const bool asked = bridge::run_page_requests(page, io, now_us);
  const auto cals = io.turn(turn_frames, all_ok, now_us);
  if (cals[0] || cals[1]) applied.clear();
  for (std::size_t i = 0; i < hands.runs.size(); ++i) {
    if (!cals[i]) continue;
    std::ostringstream said;  // also for the page: stored where, or refused and why
    hands.runs[i]->apply_calibration(cals[i]->cal, cals[i]->motions, said);
    std::cerr << said.str();
    std::string line = said.str();
    while (!line.empty() && line.back() == '\n') line.pop_back();
    if (line.starts_with("glovebridge: ")) line.erase(0, 13);
    applied.push_back({core::hand_name(hands.runs[i]->hand()), cals[i]->cal, line});
  }
  // The state can only have moved on a request, a result, or while one runs or
  // has just ended (page.running(): the last state published); an idle bridge
  // builds no JSON on its turns.
  if (asked || cals[0] || cals[1] || io.calibrating() || page.running())
    page.publish(bridge::calibration_state_json(io.state(), applied), io.calibrating());
}

// Runs until a signal, --frames, the sources' end or the outputs' end.
void run(Hands& hands, glovebridge::bridge::BoardIo& io, glovebridge::hal::BoardActions& page,
         const glovebridge::bridge::TerminalWatch& terminal,
         glovebridge::bridge::ServiceNotifier& notifier, const glovebridge::hal::Clock& clock,
         long frames) {
  using namespace glovebridge;
  auto enough = [&] {
    if (frames == 0) return false;
    for (const auto& h : hands.runs)
      if (!h->ended && static_cast<long>(h->pipe().stats().poses) < frames) return false;
    return true;
  };
  const int timeout_ms = io.has_button() || io.has_led() ? 20 : 100;
  std::vector<bridge::AppliedCalibration> applied;
  while (!g_stop && !enough()) {
    if (g_reload) {
      g_reload = 0;
      if (terminal.hung_up()) {
        std::cerr << "glovebridge: the terminal hung up; stopping\n";
        break;
      }
      for (auto& h : hands.runs) h->request_reload();
    }
    for (auto& h : hands.runs) h->poll_reload(std::cerr);
    for (auto& h : hands.runs)
      h->pipe().set_extra_status(io.calibrating() ? hal::kStatusCalibrating : 0);
    if (!turn_hands(hands, timeout_ms)) break;
    notifier.loop_alive(clock.now_us());
    for (auto& h : hands.runs) h->after_turn();
    if (hands.first().pipe().all_sinks_closed()) {
      // `| head -1` exited, or the terminal was closed: nobody reads any more.
      std::cerr << "glovebridge: every output is closed; stopping\n";
      break;
    }
    turn_board_io(hands, io, page, applied, clock.now_us());
  }
}

void print_stats(Hands& hands) {
  using namespace glovebridge;
  for (const auto& h : hands.runs) {
    const auto s = h->pipe().source().stats();
    std::cerr << "source" << (hands.two ? std::string(" ") + core::hand_name(h->hand()) : "")
              << ": frames " << s.frames << ", malformed " << s.malformed << ", resyncs "
              << s.resyncs << ", losses " << s.losses << "\n";
  }
  for (const auto& k : hands.first().pipe().sinks()) {
    const auto ks = k->stats();
    std::cerr << "sink " << k->describe() << ": sent " << ks.sent << ", dropped " << ks.dropped
              << ", errors " << ks.errors << "\n";
  }
  for (const auto& h : hands.runs) {
    const auto& p = h->pipe().stats();
    std::cerr << "pipeline" << (hands.two ? std::string(" ") + core::hand_name(h->hand()) : "")
              << ": poses " << p.poses << ", timeouts " << p.timeouts << ", model reloads "
              << p.model_reloads << ", refused " << p.model_refusals << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace glovebridge;
  CLI::App app{kDescription, "glovebridge"};
  Options o;
  add_options(app, o);
  CLI11_PARSE(app, argc, argv);

  try {
    const hal::Board board = hal::load_board(o.board_path);
    // Declared before the hands: their sources and sinks keep a reference to it.
    hal::MonotonicClock clock;
    // The first hand's model names the motions in the sinks, and its glove is
    // the one the views draw.
    Hands hands;
    open_hands(board, o, clock, hands);
    // The board's page runs the button's calibration too (hal/board_actions.hpp).
    const auto page = std::make_shared<hal::BoardActions>();
    o.web.board = page;
    for (auto& s :
         bridge::make_sinks(board, hands.first().running(), view_of(o.view_name), clock, o.web)) {
      std::shared_ptr<hal::PoseSink> shared(std::move(s));
      for (auto& h : hands.runs) h->pipe().add_sink(shared);
    }
    // The button's calibration captures each hand's running motions.
    bridge::BoardIo io(board, [&hands](int h) {
      std::vector<std::string> names;
      for (const auto& m : hands.runs[static_cast<std::size_t>(h)]->running().motions)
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
    for (const auto& h : hands.runs) {
      std::cerr << "glovebridge: board " << board.name << ", " << h->label()
                << "source: " << h->pipe().source().describe() << ", model: "
                << (h->use_default() ? "compiled-in " + h->running().name : h->model_path())
                << ", method: " << o.method << "\n";
    }
    if (hands.hub) hands.hub->start();
    // Under systemd (Type=notify): ready now, then pinged from every turn of the
    // loop, so a loop that stops turning is restarted by the watchdog.
    bridge::ServiceNotifier notifier;
    notifier.ready("streaming from " + hands.first().pipe().source().describe());
    page->publish(bridge::calibration_state_json(io.state(), {}), false);  // the page's first look
    run(hands, io, *page, terminal, notifier, clock, o.frames);
    notifier.stopping();
    if (o.stats) print_stats(hands);
  } catch (const std::exception& e) {
    std::cerr << "glovebridge: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
