// glovectl view: the web view (a 3-D hand in the browser, docs/WEB_VIEW.md)
// fed from a recording or from another program's JSON lines, without a glove:
//
//   glovectl view --from play rec.csv            a joint CSV through the estimator
//   glovectl view --from json poses.jsonl        glovebridge's JSON lines, at their pace
//   glovectl view --from hid                     the glovebridge HID device (glovectl hid)
//   glovectl view --from hid --reader "--device /dev/hidraw3"
//   glovectl view --from can --reader "--iface can0"     (glovectl can)
//   candump -L can0 | glovectl view --from can           a candump log on stdin
// --from hid|can runs this program's own `hid --json` / `can --json` with the
// --reader options, so the view decodes and checks exactly as those commands do.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "glovebridge/hal/outputs/web_server.hpp"
#include "glovebridge/hal/outputs/web_sink.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/model_file.hpp"
#include "pose_stream.hpp"

namespace glovebridge::glovectl {
namespace {

struct ViewArgs {
  PoseSourceArgs source;
  std::string listen = "127.0.0.1:8075", assets, model;
  bool fast = false, hold = false;
};

int run_view(const ViewArgs& a) {
  const model::ModelSpec spec =
      a.model.empty() ? model::default_model() : model::read_model_file(a.model);
  hal::outputs::WebServerOptions opt;
  hal::outputs::parse_listen(a.listen, opt.host, opt.port);
  opt.assets_dir = hal::outputs::find_web_assets(a.assets);
  std::vector<std::string> names;
  for (const auto& m : spec.motions) names.push_back(m.name);
  // The server is up before the first pose so a browser can be waiting for it.
  hal::outputs::WebSink sink(opt, names,
                             "glovectl view " + (a.source.file == "-" ? "stdin" : a.source.file));
  const PoseStreamOptions so = pose_stream_options(a.source, !a.fast);
  const auto stream = open_pose_stream(so, spec);
  std::uint64_t n = 0;
  while (const auto p = stream->next()) {
    sink.publish(*p);
    ++n;
  }
  const auto st = sink.stats();
  std::cerr << "glovectl view: " << n << " poses, " << stream->malformed()
            << " malformed lines skipped, viewers dropped " << st.dropped << "\n";
  if (const std::string why = stream->failure(); !why.empty()) {
    std::cerr << "glovectl view: " << why << "\n";
    return kExitBadInput;
  }
  if (a.hold) {
    std::cerr << "glovectl view: the end; still serving the last pose (Ctrl-C stops)\n";
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    int sig = 0;
    sigwait(&set, &sig);
  }
  return stream->malformed() > 0 && n == 0 ? kExitBadInput : kExitOk;
}

}  // namespace

void add_view_command(CLI::App& app) {
  const auto [cmd, a] = add_command<ViewArgs>(
      app, "view",
      "Show poses as a 3-D hand in the browser (the web view) from a recording or JSON lines",
      run_view);
  add_pose_source_options(cmd, a->source);
  cmd->add_option("--listen", a->listen,
                  "HOST:PORT (default 127.0.0.1:8075, this machine only; 0.0.0.0:PORT opens it "
                  "to the network)");
  cmd->add_option("--web-assets", a->assets, "folder with page/ and node_modules/three");
  cmd->add_option("--model", a->model, "model file (motion names, the estimator for --from play)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--fast", a->fast, "do not pace a file by its time stamps");
  cmd->add_flag("--hold", a->hold, "keep serving the last pose after the end (until Ctrl-C)");
}

}  // namespace glovebridge::glovectl
