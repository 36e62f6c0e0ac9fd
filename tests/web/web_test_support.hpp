#pragma once
// What the web server's tests share: a throw-away asset folder (the real one
// needs npm's three.js, which a plain build may not have; the browser test
// uses it), the options of a server on any free port, and a bounded wait.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "glovebridge/hal/outputs/web_server.hpp"

namespace glovebridge::hal::outputs::test {

struct Assets {
  std::filesystem::path dir;
  Assets() {
    static std::atomic<int> n{0};
    dir = std::filesystem::temp_directory_path() /
          ("gb-web-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
    for (const WebAsset& a : web_assets()) {
      std::filesystem::create_directories((dir / a.file).parent_path());
      std::ofstream(dir / a.file) << "/* " << a.file << " */\n";
    }
  }
  ~Assets() { std::filesystem::remove_all(dir); }
};

inline WebServerOptions options(const Assets& a, std::size_t queue = 256) {
  WebServerOptions o;
  o.port = 0;
  o.assets_dir = a.dir.string();
  o.meta_json = "{\"title\":\"t\"}";
  o.queue = queue;
  return o;
}

// Polls `done` until it holds, for a generous bound (the machine may be busy).
template <class F>
bool wait_for(F done, int seconds = 60) {
  for (int i = 0; i < seconds * 100; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return done();
}

}  // namespace glovebridge::hal::outputs::test
