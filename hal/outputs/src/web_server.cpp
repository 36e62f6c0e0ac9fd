#include "glovebridge/hal/outputs/web_server.hpp"

#include <microhttpd.h>
#include <netdb.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <unordered_set>

#include "glovebridge/hal/board_actions.hpp"
#include "glovebridge/hal/outputs/web_access.hpp"
#include "glovebridge/hal/outputs/web_codec.hpp"
#include "glovebridge/hal/outputs/web_recordings.hpp"

#ifndef GLOVEBRIDGE_WEB_SOURCE_DIR
#define GLOVEBRIDGE_WEB_SOURCE_DIR ""
#endif

namespace glovebridge::hal::outputs {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string read_whole(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// URL -> file below the assets folder. three.module.js imports ./three.core.js,
// so both come from the same folder; the add-ons keep their folders under
// /three/addons/ (GLTFLoader imports ../utils/...).
constexpr WebAsset kAssets[] = {
    {"/", "page/index.html"},
    {"/app.js", "page/app.js"},
    {"/hand.js", "page/hand.js"},
    {"/plot.js", "page/plot.js"},
    {"/style.css", "page/style.css"},
    {"/board.js", "page/board.js"},
    {"/models/left.glb", "page/models/left.glb"},
    {"/models/right.glb", "page/models/right.glb"},
    {"/three/three.module.js", "node_modules/three/build/three.module.js"},
    {"/three/three.core.js", "node_modules/three/build/three.core.js"},
    {"/three/addons/loaders/GLTFLoader.js",
     "node_modules/three/examples/jsm/loaders/GLTFLoader.js"},
    {"/three/addons/controls/OrbitControls.js",
     "node_modules/three/examples/jsm/controls/OrbitControls.js"},
    {"/three/addons/utils/BufferGeometryUtils.js",
     "node_modules/three/examples/jsm/utils/BufferGeometryUtils.js"},
    {"/three/addons/utils/SkeletonUtils.js",
     "node_modules/three/examples/jsm/utils/SkeletonUtils.js"},
};

constexpr const char* kNpmThree = "node_modules/three/";

// Where an installed tree (the package) keeps a three.js file: build/X as
// three/X, examples/jsm/X as three/addons/X (no node_modules there).
fs::path installed_three(const std::string& file) {
  std::string rest = file.substr(std::strlen(kNpmThree));
  if (rest.starts_with("build/")) return fs::path("three") / rest.substr(6);
  if (rest.starts_with("examples/jsm/")) return fs::path("three/addons") / rest.substr(13);
  return fs::path("three") / rest;
}

std::string type_of(const std::string& file) {
  if (file.ends_with(".html")) return "text/html; charset=utf-8";
  if (file.ends_with(".js")) return "text/javascript; charset=utf-8";
  if (file.ends_with(".css")) return "text/css; charset=utf-8";
  if (file.ends_with(".glb")) return "model/gltf-binary";
  return "application/octet-stream";
}

// One TCP connection, from accept to close (MHD's connection notifications).
struct Conn {
  int fd = -1;
  std::string peer;         // numeric address: the per-address stream count
  Clock::time_point due{};  // a whole request header must have come by then
  bool awaiting = true;     // no request header yet (since connect or the last reply)
  bool cut = false;
};

// Every connection is a descriptor: the soft limit (often 1024) is raised
// toward the hard one so that the connection cap, not EMFILE, is what holds;
// where the hard limit is lower, the cap comes down to fit under it.
int fit_descriptor_limit(int connections) {
  constexpr int kOthers = 64;  // the bridge's own files, sockets and devices
  rlimit r{};
  if (::getrlimit(RLIMIT_NOFILE, &r) != 0) return connections;
  const rlim_t need = static_cast<rlim_t>(connections + kOthers);
  if (r.rlim_cur < need) {
    r.rlim_cur = r.rlim_max == RLIM_INFINITY || r.rlim_max > need ? need : r.rlim_max;
    ::setrlimit(RLIMIT_NOFILE, &r);
    ::getrlimit(RLIMIT_NOFILE, &r);
  }
  if (r.rlim_cur != RLIM_INFINITY && r.rlim_cur < need)
    return std::max(8, static_cast<int>(r.rlim_cur) - kOthers);
  return connections;
}

MHD_Response* text_response(const char* text) {
  return MHD_create_response_from_buffer(std::strlen(text), const_cast<char*>(text),
                                         MHD_RESPMEM_PERSISTENT);
}

}  // namespace

struct WebServer::Impl {
  // One event stream (GET /events): what is left to write and where in the ring.
  struct Stream {
    Impl* owner = nullptr;
    MHD_Connection* conn = nullptr;
    std::string peer;
    std::uint64_t cursor = 0;
    bool started = false;
    bool suspended = false;  // waiting for a frame; push() or the keep-alive resumes it
    std::string pending;
    std::size_t off = 0;
    Clock::time_point last_write{};
  };

  WebServerOptions opt;
  BoundSocket bound;
  bool token_made = false;
  std::map<std::string, std::pair<std::string, std::string>> assets;  // url -> body, type
  std::map<std::string, MHD_Response*> responses;                     // url -> reused reply
  ~Impl() {  // also when the constructor throws (a port in use) after the assets
    for (auto& [u, r] : responses) MHD_destroy_response(r);
  }
  MHD_Daemon* daemon = nullptr;

  // The ring: frame n lives at ring[n % size] while n >= next - size.
  mutable std::mutex m;
  std::vector<std::string> ring;
  std::uint64_t next = 0;
  bool stopping = false;
  std::vector<Stream*> streams;

  std::mutex conns_m;  // the connections' records (the sweeper reads them)
  std::unordered_set<Conn*> conns;

  std::mutex sweep_m;
  std::condition_variable sweep_cv;
  bool sweep_stop = false;
  std::thread sweeper;

  std::atomic<std::uint64_t> sent{0}, dropped{0}, connections{0}, refused{0}, cut{0};
  std::atomic<int> clients{0}, open{0};

  void load_assets() {
    for (const auto& [url, file] : kAssets) {
      fs::path p = fs::path(opt.assets_dir) / file;
      std::string body = read_whole(p);
      // An installed tree keeps three.js's files in three/ (no node_modules in a
      // package); a source tree has them where npm put them.
      if (body.empty() && std::string(file).starts_with(kNpmThree)) {
        p = fs::path(opt.assets_dir) / installed_three(file);
        body = read_whole(p);
      }
      if (body.empty()) {
        throw std::runtime_error(
            "web view: cannot read " + p.string() +
            (std::string(file).starts_with("node_modules")
                 ? " (three.js is installed by npm: run scripts/setup-web.sh, or "
                   "`npm ci --prefix web`; scripts/run.sh and scripts/test.sh do it)"
                 : " (the page's own files: is --web-assets / GLOVEBRIDGE_WEB_DIR right?)"));
      }
      assets[url] = {std::move(body), type_of(file)};
    }
    for (auto& [url, a] : assets) {
      MHD_Response* r =
          MHD_create_response_from_buffer(a.first.size(), a.first.data(), MHD_RESPMEM_PERSISTENT);
      MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_TYPE, a.second.c_str());
      MHD_add_response_header(r, MHD_HTTP_HEADER_CACHE_CONTROL, "no-cache");
      responses[url] = r;
    }
  }

  MHD_Result reply(MHD_Connection* c, unsigned status, const char* text,
                   const char* header = nullptr, const char* value = nullptr) {
    if (status >= 400) ++refused;
    MHD_Response* r = text_response(text);
    MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_TYPE, "text/plain; charset=utf-8");
    if (header) MHD_add_response_header(r, header, value);
    const MHD_Result q = MHD_queue_response(c, status, r);
    MHD_destroy_response(r);
    return q;
  }

  // The token from the address (?token=), a cookie, or an Authorization header.
  bool authorised(MHD_Connection* c, bool& from_query) const {
    from_query = false;
    if (opt.token.empty()) return true;
    if (const char* q = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "token");
        q && same_secret(q, opt.token)) {
      from_query = true;
      return true;
    }
    if (const char* k = MHD_lookup_connection_value(c, MHD_COOKIE_KIND, kTokenCookie);
        k && same_secret(k, opt.token))
      return true;
    const char* a = MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_AUTHORIZATION);
    return a && std::strncmp(a, "Bearer ", 7) == 0 && same_secret(a + 7, opt.token);
  }

  MHD_Result on_request(MHD_Connection* c, const char* url, const char* method, void** req) {
    if (*req) return MHD_YES;  // a body's later parts: GET has none worth reading
    *req = this;
    auto* rec = static_cast<Conn*>(
        MHD_get_connection_info(c, MHD_CONNECTION_INFO_SOCKET_CONTEXT)->socket_context);
    if (rec) {
      std::lock_guard lk(conns_m);
      rec->awaiting = false;
    }
    const std::string u = url;
    const bool post = std::strcmp(method, "POST") == 0;
    const bool action = u.starts_with("/calibration/");
    if (action && !post)
      return reply(c, MHD_HTTP_METHOD_NOT_ALLOWED, "an action is a POST\n", MHD_HTTP_HEADER_ALLOW,
                   "POST");
    if (!action && std::strcmp(method, "GET") != 0 && std::strcmp(method, "HEAD") != 0)
      return reply(c, MHD_HTTP_METHOD_NOT_ALLOWED, "GET or HEAD only\n", MHD_HTTP_HEADER_ALLOW,
                   "GET, HEAD");
    if (MHD_get_connection_values(c, MHD_HEADER_KIND, nullptr, nullptr) > opt.max_header_lines)
      return reply(c, MHD_HTTP_REQUEST_HEADER_FIELDS_TOO_LARGE, "too many header lines\n");
    bool from_query = false;
    if (!authorised(c, from_query))
      return reply(c, MHD_HTTP_UNAUTHORIZED,
                   "glovebridge web view: this page needs the access token that glovebridge "
                   "printed when it started: open the address it printed "
                   "(http://HOST:PORT/?token=...), or the board's sink web token=.\n",
                   MHD_HTTP_HEADER_WWW_AUTHENTICATE, "Bearer");
    MHD_Result q = MHD_NO;
    if (action) {
      q = serve_action(c, u.substr(std::strlen("/calibration/")));
    } else if (u == "/calibration") {
      q = json_reply(c, MHD_HTTP_OK,
                     opt.board ? opt.board->state_json() : std::string("{\"available\":false}"),
                     from_query);
    } else if (u == "/recordings") {
      q = json_reply(c, MHD_HTTP_OK, RecordingsDir(opt.recordings_dir).list_json(), from_query);
    } else if (u.starts_with("/recordings/")) {
      q = serve_recording(c, u.substr(std::strlen("/recordings/")));
    } else if (u == "/events") {
      q = serve_events(c, rec ? rec->peer : std::string());
    } else if (u == "/stats") {
      q = json_reply(c, MHD_HTTP_OK, stats_json(), from_query);
    } else if (const auto it = responses.find(u); it != responses.end()) {
      if (from_query) {
        // The reused reply has no cookie: this one, the first with ?token=, gets one.
        const auto& a = assets.at(u);
        MHD_Response* r = MHD_create_response_from_buffer(
            a.first.size(), const_cast<char*>(a.first.data()), MHD_RESPMEM_PERSISTENT);
        MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_TYPE, a.second.c_str());
        MHD_add_response_header(r, MHD_HTTP_HEADER_CACHE_CONTROL, "no-cache");
        add_cookie(r, true);
        q = MHD_queue_response(c, MHD_HTTP_OK, r);
        MHD_destroy_response(r);
      } else {
        q = MHD_queue_response(c, MHD_HTTP_OK, it->second);
      }
    } else {
      q = reply(c, MHD_HTTP_NOT_FOUND, "not found\n");
      --refused;  // a wrong address is not a refusal
    }
    return q;
  }

  MHD_Result json_reply(MHD_Connection* c, unsigned status, const std::string& body,
                        bool from_query = false) {
    if (status >= 400) ++refused;
    MHD_Response* r = MHD_create_response_from_buffer(body.size(), const_cast<char*>(body.data()),
                                                      MHD_RESPMEM_MUST_COPY);
    MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_TYPE, "application/json");
    MHD_add_response_header(r, MHD_HTTP_HEADER_CACHE_CONTROL, "no-store");
    add_cookie(r, from_query);
    const MHD_Result q = MHD_queue_response(c, status, r);
    MHD_destroy_response(r);
    return q;
  }

  static std::string error_json(const std::string& why) {
    std::string s = "{\"error\":";
    append_json_string(s, why);
    return s + "}";
  }

  // POST /calibration/start|next|abort: from the page only (its origin), the
  // token already checked; queued for the main loop (202), or why not (409).
  MHD_Result serve_action(MHD_Connection* c, const std::string& what) {
    const auto header = [c](const char* k) {
      return MHD_lookup_connection_value(c, MHD_HEADER_KIND, k);
    };
    if (const std::string why = cross_origin_problem(header("Origin"), header("Host"),
                                                     header("Sec-Fetch-Site"), !opt.token.empty());
        !why.empty())
      return json_reply(c, MHD_HTTP_FORBIDDEN, error_json("refused: " + why));
    const BoardActions::Request r = what == "start"  ? BoardActions::Request::start
                                    : what == "next" ? BoardActions::Request::next
                                                     : BoardActions::Request::abort;
    if (!opt.board || (what != "start" && what != "next" && what != "abort")) {
      MHD_Result q = json_reply(c, MHD_HTTP_NOT_FOUND,
                                error_json(opt.board ? "no action " + what + " (start, next, abort)"
                                                     : "this server runs no calibration"));
      --refused;  // a wrong address is not a refusal
      return q;
    }
    if (const std::string why = opt.board->post(r); !why.empty())
      return json_reply(c, MHD_HTTP_CONFLICT, error_json(why));
    return json_reply(c, MHD_HTTP_ACCEPTED, "{\"queued\":\"" + what + "\"}");
  }

  // GET /recordings/NAME: the file as an attachment, read-only, sent from
  // its descriptor (never read into memory); a bad name 400, none such 404.
  MHD_Result serve_recording(MHD_Connection* c, const std::string& name) {
    std::uint64_t size = 0;
    unsigned status = 0;
    std::string why;
    const int fd = RecordingsDir(opt.recordings_dir).open(name, size, status, why);
    if (fd < 0) return json_reply(c, status, error_json(why));
    MHD_Response* r = MHD_create_response_from_fd(size, fd);  // MHD closes fd
    if (!r) {
      ::close(fd);
      return json_reply(c, MHD_HTTP_INTERNAL_SERVER_ERROR, error_json("cannot send " + name));
    }
    MHD_add_response_header(
        r, MHD_HTTP_HEADER_CONTENT_TYPE,
        name.ends_with(".csv") ? "text/csv; charset=utf-8" : "application/octet-stream");
    // The name is [A-Za-z0-9._-] only (checked): safe in the header as it is.
    const std::string disp = "attachment; filename=\"" + name + "\"";
    MHD_add_response_header(r, "Content-Disposition", disp.c_str());
    MHD_add_response_header(r, "X-Content-Type-Options", "nosniff");
    const MHD_Result q = MHD_queue_response(c, MHD_HTTP_OK, r);
    MHD_destroy_response(r);
    return q;
  }

  void add_cookie(MHD_Response* r, bool from_query) const {
    if (!from_query) return;
    const std::string v =
        std::string(kTokenCookie) + "=" + opt.token + "; Path=/; HttpOnly; SameSite=Strict";
    MHD_add_response_header(r, MHD_HTTP_HEADER_SET_COOKIE, v.c_str());
  }

  std::string stats_json() const {
    const WebStats w = snapshot();
    return "{\"pushed\":" + std::to_string(w.pushed) + ",\"sent\":" + std::to_string(w.sent) +
           ",\"dropped\":" + std::to_string(w.dropped) +
           ",\"connections\":" + std::to_string(w.connections) +
           ",\"clients\":" + std::to_string(w.clients) + ",\"open\":" + std::to_string(w.open) +
           ",\"refused\":" + std::to_string(w.refused) + ",\"cut\":" + std::to_string(w.cut) + "}";
  }

  WebStats snapshot() const {
    WebStats w;
    {
      std::lock_guard lk(m);
      w.pushed = next;
    }
    w.sent = sent;
    w.dropped = dropped;
    w.connections = connections;
    w.clients = clients;
    w.open = open;
    w.refused = refused;
    w.cut = cut;
    return w;
  }

  MHD_Result serve_events(MHD_Connection* c, const std::string& peer) {
    auto* st = new Stream;
    st->owner = this;
    {
      std::lock_guard lk(m);
      const auto same = std::count_if(streams.begin(), streams.end(),
                                      [&](const Stream* x) { return x->peer == peer; });
      const char* full = static_cast<int>(streams.size()) >= opt.max_clients ? "too many viewers\n"
                         : same >= opt.streams_per_address ? "too many viewers from this address\n"
                                                           : nullptr;
      if (full) {
        delete st;
        return reply(c, MHD_HTTP_SERVICE_UNAVAILABLE, full);
      }
      st->conn = c;
      st->peer = peer;
      streams.push_back(st);
      ++clients;
      ++connections;
    }
    // A stream that takes nothing is closed after stream_stall_s without a
    // byte moved; a small send buffer makes "takes nothing" show within
    // seconds instead of after megabytes of kernel buffering.
    MHD_set_connection_option(c, MHD_CONNECTION_OPTION_TIMEOUT,
                              static_cast<unsigned>(opt.stream_stall_s));
    const int small = 16384;
    ::setsockopt(MHD_get_connection_info(c, MHD_CONNECTION_INFO_CONNECTION_FD)->connect_fd,
                 SOL_SOCKET, SO_SNDBUF, &small, sizeof small);
    MHD_Response* r =
        MHD_create_response_from_callback(MHD_SIZE_UNKNOWN, 4096, &read_stream, st, &end_stream);
    MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_TYPE, "text/event-stream");
    MHD_add_response_header(r, MHD_HTTP_HEADER_CACHE_CONTROL, "no-cache");
    const MHD_Result q = MHD_queue_response(c, MHD_HTTP_OK, r);
    MHD_destroy_response(r);  // freed (end_stream) when the connection is done with it
    return q;
  }

  // MHD asks for the stream's next bytes when the socket can take them.
  ssize_t fill(Stream& st, char* buf, std::size_t max) {
    std::lock_guard lk(m);
    if (st.off >= st.pending.size()) {
      st.pending.clear();
      st.off = 0;
      if (stopping) return MHD_CONTENT_READER_END_OF_STREAM;
      if (!st.started) {
        st.started = true;
        // A new viewer starts with the newest frame, so it draws the hand at
        // once (and a finished `glovectl view --hold` still shows its last pose).
        st.cursor = next > 0 ? next - 1 : 0;
        st.pending = "retry: 1000\nevent: meta\ndata: " + opt.meta_json + "\n\n";
      } else {
        const std::uint64_t oldest = next > ring.size() ? next - ring.size() : 0;
        if (st.cursor < oldest) {
          dropped += oldest - st.cursor;
          st.cursor = oldest;
        }
        sent += next - st.cursor;
        for (; st.cursor < next; ++st.cursor)
          st.pending += "data: " + ring[st.cursor % ring.size()] + "\n\n";
        if (st.pending.empty()) {
          if (Clock::now() - st.last_write < std::chrono::seconds(1)) {
            st.suspended = true;
            MHD_suspend_connection(st.conn);
            return 0;
          }
          st.pending = ": idle\n\n";  // a comment: finds closed sockets when nothing happens
        }
      }
    }
    const std::size_t n = std::min(max, st.pending.size() - st.off);
    std::memcpy(buf, st.pending.data() + st.off, n);
    st.off += n;
    st.last_write = Clock::now();
    return static_cast<ssize_t>(n);
  }

  void forget(Stream* st) {
    {
      std::lock_guard lk(m);
      // Frames pushed while it was open that it never got are its drops too
      // (a stalled stream closed for it has no later read to count them).
      if (st->started) dropped += next - st->cursor;
      streams.erase(std::remove(streams.begin(), streams.end(), st), streams.end());
      --clients;
    }
    delete st;
  }

  void resume_all_locked(bool only_quiet) {
    const auto now = Clock::now();
    for (Stream* st : streams) {
      if (!st->suspended) continue;
      if (only_quiet && now - st->last_write < std::chrono::seconds(1)) continue;
      st->suspended = false;
      MHD_resume_connection(st->conn);
    }
  }

  // Every quarter second: a connection that has not sent a whole request header
  // by its deadline is shut (MHD then sees the end and closes it: a slow
  // trickler cannot hold a slot by sending a byte now and then), and a stream
  // with nothing to say for a second is woken for its keep-alive comment.
  void sweep() {
    std::unique_lock lk(sweep_m);
    while (!sweep_cv.wait_for(lk, std::chrono::milliseconds(250), [&] { return sweep_stop; })) {
      {
        std::lock_guard cl(conns_m);
        const auto now = Clock::now();
        for (Conn* c : conns) {
          if (c->awaiting && !c->cut && now > c->due) {
            c->cut = true;
            ++cut;
            // The fd stays MHD's (closed by it, after our CLOSED notice, which
            // takes conns_m): shutdown only ends the conversation.
            ::shutdown(c->fd, SHUT_RDWR);
          }
        }
      }
      std::lock_guard rl(m);
      resume_all_locked(true);
    }
  }

  static MHD_Result request_cb(void* cls, MHD_Connection* c, const char* url, const char* method,
                               const char*, const char*, std::size_t* upload_size, void** req) {
    auto* s = static_cast<Impl*>(cls);
    if (*req && upload_size) *upload_size = 0;  // a body is read and thrown away
    return s->on_request(c, url, method, req);
  }
  static ssize_t read_stream(void* cls, std::uint64_t, char* buf, std::size_t max) {
    auto* st = static_cast<Stream*>(cls);
    return st->owner->fill(*st, buf, max);
  }
  static void end_stream(void* cls) {
    auto* st = static_cast<Stream*>(cls);
    st->owner->forget(st);
  }
  static void connection_cb(void* cls, MHD_Connection* c, void** ctx,
                            MHD_ConnectionNotificationCode code) {
    auto* s = static_cast<Impl*>(cls);
    std::lock_guard lk(s->conns_m);
    if (code == MHD_CONNECTION_NOTIFY_STARTED) {
      auto* rec = new Conn;
      const MHD_ConnectionInfo* fd = MHD_get_connection_info(c, MHD_CONNECTION_INFO_CONNECTION_FD);
      rec->fd = fd ? fd->connect_fd : -1;
      const MHD_ConnectionInfo* a = MHD_get_connection_info(c, MHD_CONNECTION_INFO_CLIENT_ADDRESS);
      rec->peer = a && a->client_addr ? peer_name(a->client_addr) : std::string();
      rec->due = Clock::now() + std::chrono::seconds(s->opt.header_timeout_s);
      *ctx = rec;
      s->conns.insert(rec);
      ++s->open;
    } else if (auto* rec = static_cast<Conn*>(*ctx)) {
      s->conns.erase(rec);
      delete rec;
      *ctx = nullptr;
      --s->open;
    }
  }
  static void completed_cb(void* cls, MHD_Connection* c, void**, MHD_RequestTerminationCode) {
    auto* s = static_cast<Impl*>(cls);
    const MHD_ConnectionInfo* i = MHD_get_connection_info(c, MHD_CONNECTION_INFO_SOCKET_CONTEXT);
    if (auto* rec = i ? static_cast<Conn*>(i->socket_context) : nullptr) {
      std::lock_guard lk(s->conns_m);
      rec->awaiting = true;  // kept alive: the next request's header has the same bound
      rec->due = Clock::now() + std::chrono::seconds(s->opt.header_timeout_s);
    }
  }
  static std::string peer_name(const sockaddr* sa) {
    char host[64] = "";
    const socklen_t len = sa->sa_family == AF_INET6 ? sizeof(sockaddr_in6) : sizeof(sockaddr_in);
    ::getnameinfo(sa, len, host, sizeof host, nullptr, 0, NI_NUMERICHOST);
    return host;
  }
};

WebServer::WebServer(WebServerOptions opt) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.opt = std::move(opt);
  if (s.opt.queue < 2) s.opt.queue = 2;
  s.ring.resize(s.opt.queue);
  s.load_assets();
  s.opt.max_connections = fit_descriptor_limit(s.opt.max_connections);
  s.bound = bind_listening(s.opt.host, s.opt.port);
  // Beyond loopback, never open: a token is made when none was given.
  if (!s.bound.loopback && s.opt.token.empty()) {
    s.opt.token = new_access_token();
    s.token_made = true;
  }
  // One polling thread (epoll here) for every connection: the page's files
  // come from memory and a stream's bytes from the ring, so nothing blocks it.
  s.daemon = MHD_start_daemon(
      MHD_USE_AUTO_INTERNAL_THREAD | MHD_ALLOW_SUSPEND_RESUME, 0, nullptr, nullptr,
      &Impl::request_cb, &s, MHD_OPTION_LISTEN_SOCKET, s.bound.fd, MHD_OPTION_CONNECTION_LIMIT,
      static_cast<unsigned>(s.opt.max_connections), MHD_OPTION_PER_IP_CONNECTION_LIMIT,
      static_cast<unsigned>(s.opt.connections_per_address), MHD_OPTION_CONNECTION_MEMORY_LIMIT,
      s.opt.connection_memory, MHD_OPTION_CONNECTION_TIMEOUT,
      static_cast<unsigned>(s.opt.idle_timeout_s), MHD_OPTION_NOTIFY_CONNECTION,
      &Impl::connection_cb, &s, MHD_OPTION_NOTIFY_COMPLETED, &Impl::completed_cb, &s,
      MHD_OPTION_END);
  if (!s.daemon) {
    ::close(s.bound.fd);
    throw std::runtime_error("web view: the HTTP server (libmicrohttpd) did not start on " +
                             s.bound.urls.front());
  }
  s.sweeper = std::thread([&s] { s.sweep(); });
}

WebServer::~WebServer() {
  Impl& s = *impl_;
  {
    std::lock_guard lk(s.sweep_m);
    s.sweep_stop = true;
  }
  s.sweep_cv.notify_all();
  s.sweeper.join();
  {
    // Streams end their chunked replies properly (a browser then reconnects
    // quietly); MHD must not be stopped with a connection still suspended.
    std::lock_guard lk(s.m);
    s.stopping = true;
    s.resume_all_locked(false);
  }
  for (int i = 0; i < 100 && s.clients.load() > 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  {
    std::lock_guard lk(s.m);
    s.resume_all_locked(false);  // none can suspend again (stopping), but be sure
  }
  MHD_stop_daemon(s.daemon);  // closes the listening socket and every connection
}

void WebServer::push(std::string frame_json) {
  std::lock_guard lk(impl_->m);
  impl_->ring[impl_->next % impl_->ring.size()] = std::move(frame_json);
  ++impl_->next;
  impl_->resume_all_locked(false);
}

WebStats WebServer::stats() const { return impl_->snapshot(); }
int WebServer::port() const { return impl_->bound.port; }
std::string WebServer::url() const { return impl_->bound.urls.front(); }
const std::vector<std::string>& WebServer::urls() const { return impl_->bound.urls; }
const std::vector<std::string>& WebServer::interfaces() const { return impl_->bound.interfaces; }
bool WebServer::loopback_only() const { return impl_->bound.loopback; }
const std::string& WebServer::token() const { return impl_->opt.token; }
bool WebServer::token_made() const { return impl_->token_made; }

std::span<const WebAsset> web_assets() { return kAssets; }

std::string find_web_assets(const std::string& explicit_dir) {
  if (!explicit_dir.empty()) return explicit_dir;
  if (const char* env = std::getenv("GLOVEBRIDGE_WEB_DIR"); env && *env) return env;
  // Installed beside the program (PREFIX/bin/glovebridge -> PREFIX/share/glovebridge/web),
  // wherever the package put the prefix; else the source tree's web/ (a build tree).
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share/glovebridge/web";
    if (fs::exists(installed / "page/index.html", ec)) return installed.string();
  }
  return GLOVEBRIDGE_WEB_SOURCE_DIR;
}

}  // namespace glovebridge::hal::outputs
