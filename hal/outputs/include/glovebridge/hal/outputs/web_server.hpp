#pragma once
// The web view's port: a small HTTP server (GNU libmicrohttpd, Debian's
// libmicrohttpd-dev) on one internal thread that serves the page's assets
// from memory and streams frames to each browser as server-sent events
// (GET /events). Why libmicrohttpd: it bounds what a client can take
// (connections in all and from one address, memory per connection, which
// caps a request's header, and an idle timeout), where cpp-httplib 0.11 capped
// only one header line's length (issue 27; docs/WEB_VIEW.md). The project adds
// the rest: a deadline for a whole request header (a slow trickler is cut),
// a count of header lines, event streams per address, the access token.
//
// The hand-off never makes the caller wait for a browser: push() takes a
// mutex that the server thread holds only to copy strings out of a fixed ring
// (never during network I/O) and wakes the streams waiting for a frame. Each
// stream keeps its own cursor into the ring; one that falls more than `queue`
// frames behind skips to the oldest frame still held and the skipped frames
// are counted as its drops.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "glovebridge/hal/outputs/web_listen.hpp"  // parse_listen

namespace glovebridge::hal {
class BoardActions;  // glovebridge/hal/board_actions.hpp
}

namespace glovebridge::hal::outputs {

struct WebServerOptions {
  std::string host = "127.0.0.1";  // loopback only unless --listen says otherwise
  int port = 8075;                 // 0: any free port (tests)
  std::string assets_dir;          // folder holding page/ and node_modules/three
  std::string meta_json;           // sent first on every connection (`event: meta`)
  std::size_t queue = 256;         // frames held for slow clients (3.4 s at 75 Hz)
  int max_clients = 8;             // event streams at once; more get 503
  int streams_per_address = 3;     // event streams from one address; more get 503
  // Required on every request when not empty; made by the server when the
  // address bound is beyond loopback and none is given (web_access.hpp).
  std::string token;
  int max_connections = 1000;        // connections at once, all addresses
  int connections_per_address = 16;  // from one address (the rest are closed at once)
  // Per connection: a whole request header must fit (more: 431). Above 32 KiB
  // libmicrohttpd maps it with mmap, so a closed connection's pages go back
  // to the system at once (below, malloc's heap kept 2.3 MB after 500 idle).
  std::size_t connection_memory = 36864;
  int max_header_lines = 64;  // more: 431
  int header_timeout_s = 5;   // connect (or last reply) to a whole header, else cut
  int idle_timeout_s = 10;    // nothing moved either way: closed
  int stream_stall_s = 5;     // an event stream that takes nothing: closed
  // The board's page (hal/board_actions.hpp): the calibration it may run (none:
  // GET /calibration says unavailable, its actions are 404) and the folder
  // of recordings it lists and serves (empty: none).
  std::shared_ptr<hal::BoardActions> board;
  std::string recordings_dir;
};

struct WebStats {
  std::uint64_t pushed = 0;       // frames handed to the server
  std::uint64_t sent = 0;         // frames written to clients, summed over clients
  std::uint64_t dropped = 0;      // frames skipped by slow clients, summed over clients
  std::uint64_t connections = 0;  // event streams opened so far
  int clients = 0;                // event streams open now
  int open = 0;                   // connections open now (all kinds)
  std::uint64_t refused = 0;      // requests answered 401, 405, 431 (too many lines) or 503
  std::uint64_t cut = 0;          // connections closed for not sending a header in time
};

class WebServer {
 public:
  // Loads the assets and binds; throws std::runtime_error naming the missing
  // file or the address that could not be bound and why.
  explicit WebServer(WebServerOptions opt);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  void push(std::string frame_json);
  WebStats stats() const;
  int port() const;
  // The first address bound (a viewer's URL), and every one (each of the
  // machine's addresses for 0.0.0.0 or ::), each with its interface.
  std::string url() const;
  const std::vector<std::string>& urls() const;
  const std::vector<std::string>& interfaces() const;
  bool loopback_only() const;
  const std::string& token() const;  // empty: none asked (loopback without one)
  bool token_made() const;           // made for this run (none was given)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The files the page is made of: the URL each is served at and its path below
// the assets folder (a source tree's; an installed one keeps three.js's under
// three/). All are read at start; one missing stops the web view with its name.
struct WebAsset {
  const char* url;
  const char* file;
};
std::span<const WebAsset> web_assets();

// Where the page's assets are: `explicit_dir` if given, else
// $GLOVEBRIDGE_WEB_DIR, else the installed folder if it exists, else the
// source tree's web/ folder (compiled in).
std::string find_web_assets(const std::string& explicit_dir);

}  // namespace glovebridge::hal::outputs
