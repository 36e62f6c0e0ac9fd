#include "web_sink.hpp"

#include <iostream>
#include <stdexcept>

#include "web_codec.hpp"

namespace glovebridge::bridge {
namespace {

WebServerOptions with_meta(WebServerOptions opt, const std::vector<std::string>& motions,
                           const std::string& title) {
  opt.meta_json = web_meta_json(title, motions);
  return opt;
}

}  // namespace

WebSink::WebSink(WebServerOptions opt, const std::vector<std::string>& motion_names,
                 const std::string& title)
    : server_(with_meta(std::move(opt), motion_names, title)) {
  std::cerr << "glovebridge: web view on " << server_.url() << "\n";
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
  e.check_keys({"listen", "assets", "queue", "clients"});
  WebServerOptions opt;
  if (const auto it = e.options.find("listen"); it != e.options.end()) {
    try {
      parse_listen(it->second, opt.host, opt.port);
    } catch (const std::invalid_argument& x) {
      throw hal::BoardError(e.where() + ": sink web: " + x.what());
    }
  }
  std::string assets;
  if (const auto it = e.options.find("assets"); it != e.options.end()) assets = it->second;
  opt.assets_dir = find_web_assets(assets);
  auto number = [&](const char* key, long lo, long hi, long def) {
    const auto it = e.options.find(key);
    if (it == e.options.end()) return def;
    char* end = nullptr;
    const long v = std::strtol(it->second.c_str(), &end, 10);
    if (it->second.empty() || *end != '\0' || v < lo || v > hi)
      throw hal::BoardError(e.where() + ": sink web: " + key + "=" + it->second + " is not " +
                            std::to_string(lo) + ".." + std::to_string(hi));
    return v;
  };
  opt.queue = static_cast<std::size_t>(number("queue", 2, 4096, 256));
  opt.max_clients = static_cast<int>(number("clients", 1, 32, 4));
  return opt;
}

}  // namespace glovebridge::bridge
