#include "glovebridge/hal/outputs/web_sink.hpp"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include "glovebridge/hal/outputs/web_access.hpp"
#include "glovebridge/hal/outputs/web_codec.hpp"
#include "glovebridge/hal/outputs/web_part.hpp"

namespace glovebridge::hal::outputs {
namespace {

WebServerOptions with_meta(WebServerOptions opt, const std::vector<std::string>& motions,
                           const std::string& title) {
  opt.meta_json = web_meta_json(title, motions);
  return opt;
}

}  // namespace

WebSink::WebSink(WebServerOptions opt, const std::vector<std::string>& motion_names,
                 const std::string& title)
    : assets_dir_(opt.assets_dir), server_(with_meta(std::move(opt), motion_names, title)) {
  const std::string& token = server_.token();
  const std::string query = token.empty() ? "" : "?token=" + token;
  if (server_.loopback_only()) {
    std::cerr << "glovebridge: web view on " << server_.url() << query
              << " (this machine only; page from " << assets_dir_ << ")\n";
    return;
  }
  // Who can connect, said where the user looks: the addresses bound, and that
  // the token is all that keeps the rest of those networks out.
  std::cerr << "glovebridge: WARNING: the web view listens beyond this machine: anyone who can "
               "reach one of these addresses and has the access token can watch the hand (the "
               "token and the frames travel unencrypted; on a network you do not trust use "
               "an SSH tunnel to 127.0.0.1 instead, docs/WEB_VIEW.md):\n";
  const auto& urls = server_.urls();
  const auto& ifs = server_.interfaces();
  for (std::size_t i = 0; i < urls.size(); ++i)
    std::cerr << "  " << urls[i] << query << (ifs[i].empty() ? "" : "  (" + ifs[i] + ")") << "\n";
  std::cerr << "glovebridge: web view: page from " << assets_dir_ << "; access token "
            << (server_.token_made() ? "made for this run (a board's `sink web token=...` keeps "
                                       "one across runs)"
                                     : "from the board file")
            << "\n";
}

void WebSink::publish(const hal::Pose& pose) {
  server_.push(web_frame_json(pose));
  ++published_;
}

hal::SinkStats WebSink::stats() const {
  const WebStats w = server_.stats();
  return hal::SinkStats{published_, w.dropped, 0};
}

WebServerOptions web_options(const hal::BoardEntry& e) {
  e.check_keys(web_sink_keys());
  WebServerOptions opt;
  if (const auto it = e.options.find("listen"); it != e.options.end()) {
    try {
      parse_listen(it->second, opt.host, opt.port);
    } catch (const std::invalid_argument& x) {
      throw hal::BoardError(e.where() + ": sink web: " + x.what());
    }
  }
  opt.assets_dir = find_web_assets(e.get_or("assets", ""));
  opt.queue = static_cast<std::size_t>(e.get_int("queue", 256, 2, 4096));
  opt.max_clients = static_cast<int>(e.get_int("clients", opt.max_clients, 1, 32));
  opt.max_connections = static_cast<int>(e.get_int("connections", opt.max_connections, 8, 4096));
  opt.token = e.get_or("token", "");
  opt.recordings_dir = e.get_or("recordings", "");
  if (const std::string why = token_problem(opt.token); !opt.token.empty() && !why.empty())
    throw hal::BoardError(e.where() + ": sink web: token: " + why);
  return opt;
}

std::string default_recordings_dir() {
  // systemd's StateDirectory= (the service's /var/lib/glovebridge): its first folder.
  const char* state = std::getenv("STATE_DIRECTORY");
  if (!state || !*state) return "";
  const std::string first(state, std::strcspn(state, ":"));
  return first + "/recordings";
}

}  // namespace glovebridge::hal::outputs
