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
    : assets_dir_(opt.assets_dir), server_(with_meta(std::move(opt), motion_names, title)) {
  std::cerr << "glovebridge: web view on " << server_.url() << " (page from " << assets_dir_
            << ")\n";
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
  opt.assets_dir = find_web_assets(e.get_or("assets", ""));
  opt.queue = static_cast<std::size_t>(e.get_int("queue", 256, 2, 4096));
  opt.max_clients = static_cast<int>(e.get_int("clients", 4, 1, 32));
  return opt;
}

}  // namespace glovebridge::bridge
