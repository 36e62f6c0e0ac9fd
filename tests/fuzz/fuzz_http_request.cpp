// libFuzzer target: HTTP requests to the bridge's web view, as a browser (or
// anyone on the network, with --listen) sends them. One real WebServer (the
// class the bridge runs: libmicrohttpd with the viewer's routes, the event
// stream, /stats) listens on a loopback port; each input is written to a fresh
// connection, the write side is shut, and the reply is read until the server
// closes or 200 ms pass (the event stream never closes by itself). Frames are
// pushed meanwhile so a stream always has something to send. The project's
// own parsing here is the --listen address (parse_listen, fed the input's
// first line), the route table and the header-line count; the request parser
// is libmicrohttpd's, run with the viewer's limits. A crash, leak or sanitizer
// report is a find.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "glovebridge/hal/outputs/web_server.hpp"

namespace {

namespace fs = std::filesystem;
using glovebridge::hal::outputs::WebServer;
using glovebridge::hal::outputs::WebServerOptions;

struct Viewer {
  fs::path dir;
  std::unique_ptr<WebServer> server;
  std::atomic<bool> run{true};
  std::thread pusher;

  Viewer() {
    ::signal(SIGPIPE, SIG_IGN);  // as the bridge does: a closed socket is an error, not a kill
    char tmpl[] = "/tmp/glovebridge-fuzz-web-XXXXXX";
    if (!::mkdtemp(tmpl)) std::abort();
    dir = tmpl;
    // Small stand-ins for the page's files (every one of web_server.cpp's
    // kAssets, which the server loads at start): the routes and the stream are
    // what is fuzzed, not the page's bytes.
    for (const char* f :
         {"page/index.html", "page/app.js", "page/hand.js", "page/plot.js", "page/style.css",
          "page/board.js", "page/models/left.glb", "page/models/right.glb",
          "node_modules/three/build/three.module.js", "node_modules/three/build/three.core.js",
          "node_modules/three/examples/jsm/loaders/GLTFLoader.js",
          "node_modules/three/examples/jsm/controls/OrbitControls.js",
          "node_modules/three/examples/jsm/utils/BufferGeometryUtils.js",
          "node_modules/three/examples/jsm/utils/SkeletonUtils.js"}) {
      fs::create_directories((dir / f).parent_path());
      std::ofstream(dir / f) << "// " << f << "\n";
    }
    WebServerOptions o;
    o.port = 0;
    o.assets_dir = dir.string();
    o.meta_json = R"({"title":"fuzz","joints":[],"motions":[]})";
    o.queue = 8;
    server = std::make_unique<WebServer>(o);
    pusher = std::thread([this] {
      std::uint64_t n = 0;
      while (run) {
        server->push("{\"seq\":" + std::to_string(n++) + "}");
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    });
  }
  ~Viewer() {
    run = false;
    pusher.join();
    server.reset();
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

Viewer* viewer = nullptr;

void exchange(const std::uint8_t* data, std::size_t size) {
  const int s = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (s < 0) return;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(viewer->server->port()));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n = ::send(s, data + done, size - done, MSG_NOSIGNAL);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    ::shutdown(s, SHUT_WR);
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
    char buf[4096];
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            end - std::chrono::steady_clock::now())
                            .count();
      if (left <= 0) break;
      pollfd p{s, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left)) <= 0) break;
      if (::recv(s, buf, sizeof buf, 0) <= 0) break;  // closed: the reply is complete
    }
  }
  ::close(s);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  viewer = new Viewer;
  std::atexit([] { delete viewer; });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string host = "127.0.0.1";
  int port = 0;
  try {
    glovebridge::hal::outputs::parse_listen(text.substr(0, text.find('\n')), host, port);
    if (port < 0 || port > 65535) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  exchange(data, size);
  return 0;
}
