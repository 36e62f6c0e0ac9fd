#pragma once
// The web view's port: a small HTTP server (cpp-httplib, Debian's
// libcpp-httplib-dev) on its own threads that serves the page's assets from
// memory and streams frames to each browser as server-sent events
// (GET /events). Why SSE and not WebSocket: the stream goes one way, the
// browser's EventSource reconnects by itself after a server restart, and
// cpp-httplib is one small Debian library (docs/WEB_VIEW.md).
//
// The hand-off never makes the caller wait for a browser: push() takes a
// mutex that the server threads hold only to copy strings out of a fixed ring
// (never during network I/O). Each client keeps its own cursor into the ring;
// a client that falls more than `queue` frames behind skips to the oldest
// frame still held and the skipped frames are counted as its drops.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace glovebridge::bridge {

struct WebServerOptions {
  std::string host = "127.0.0.1";  // loopback only unless --listen says otherwise
  int port = 8075;                 // 0: any free port (tests)
  std::string assets_dir;          // folder holding page/ and node_modules/three
  std::string meta_json;           // sent first on every connection (`event: meta`)
  std::size_t queue = 256;         // frames held for slow clients (3.4 s at 75 Hz)
  int max_clients = 4;             // event streams at once; more get 503
};

struct WebStats {
  std::uint64_t pushed = 0;       // frames handed to the server
  std::uint64_t sent = 0;         // frames written to clients, summed over clients
  std::uint64_t dropped = 0;      // frames skipped by slow clients, summed over clients
  std::uint64_t connections = 0;  // event streams opened so far
  int clients = 0;                // event streams open now
};

class WebServer {
 public:
  // Loads the assets and binds; throws std::runtime_error naming the missing
  // file or the address that could not be bound.
  explicit WebServer(WebServerOptions opt);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  void push(std::string frame_json);
  WebStats stats() const;
  int port() const;
  std::string url() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// "HOST:PORT" (or ":PORT", or "PORT") into host and port; throws
// std::invalid_argument with the reason.
void parse_listen(const std::string& text, std::string& host, int& port);

// Where the page's assets are: `explicit_dir` if given, else
// $GLOVEBRIDGE_WEB_DIR, else the installed folder if it exists, else the
// source tree's web/ folder (compiled in).
std::string find_web_assets(const std::string& explicit_dir);

}  // namespace glovebridge::bridge
