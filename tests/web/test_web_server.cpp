// The web server over real sockets: it serves the page's files, streams every
// frame to a reader that keeps up, and a viewer that reads nothing loses
// frames for itself only (counted) while push() never waits for it, and is
// closed after its stall bound.
#include <gtest/gtest.h>
#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "glovebridge/hal/outputs/web_server.hpp"
#include "raw_http.hpp"
#include "web_test_support.hpp"

namespace glovebridge::hal::outputs {
namespace {

using test::get;
using test::RawConn;
using test::wait_for;

TEST(WebServer, ServesThePageFilesFromMemory) {
  test::Assets a;
  WebServer s(test::options(a));
  auto r = get(s.port(), "/");
  EXPECT_EQ(r->status(), 200);
  EXPECT_NE(r->text().find("page/index.html"), std::string::npos);
  EXPECT_NE(r->text().find("Content-Type: text/html; charset=utf-8"), std::string::npos);
  EXPECT_EQ(get(s.port(), "/three/three.core.js")->status(), 200);
  EXPECT_EQ(get(s.port(), "/nothing-here")->status(), 404);
}

TEST(WebServer, OnlyGetAndHead) {
  test::Assets a;
  WebServer s(test::options(a));
  RawConn c(s.port());
  c.send("POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 3\r\n\r\nabc");
  c.read_until([](const std::string& t) { return t.find("\r\n\r\n") != std::string::npos; });
  EXPECT_EQ(c.status(), 405);
  EXPECT_NE(c.text().find("Allow: GET, HEAD"), std::string::npos);
}

// A server ended right after it started (`glovebridge --view web --frames 1
// --fast`) must not hang, and must give its sockets back.
TEST(WebServer, EndsWhenStoppedRightAfterItStartedAndLeaksNoSocket) {
  test::Assets a;
  const auto fds = [] {
    return std::distance(std::filesystem::directory_iterator("/proc/self/fd"),
                         std::filesystem::directory_iterator{});
  };
  const auto before = fds();
  for (int round = 0; round < 200; ++round) {
    WebServer s(test::options(a));
    EXPECT_GT(s.port(), 0);
  }
  EXPECT_EQ(fds(), before);
}

TEST(WebServer, MissingThreeJsIsAClearError) {
  test::Assets a;
  std::filesystem::remove(a.dir / "node_modules/three/build/three.module.js");
  try {
    WebServer s(test::options(a));
    FAIL() << "started without three.js";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("three.module.js"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("npm ci"), std::string::npos) << e.what();
  }
}

// The package has no node_modules: three.js's build/ files are in three/, its
// add-ons (the hand's GLTFLoader, OrbitControls) in three/addons/.
TEST(WebServer, AnInstalledTreeServesThreeJsAndItsAddOnsFromThree) {
  test::Assets a;
  std::filesystem::rename(a.dir / "node_modules/three/build", a.dir / "three");
  std::filesystem::rename(a.dir / "node_modules/three/examples/jsm", a.dir / "three/addons");
  std::filesystem::remove_all(a.dir / "node_modules");
  WebServer s(test::options(a));
  auto loader = get(s.port(), "/three/addons/loaders/GLTFLoader.js");
  EXPECT_EQ(loader->status(), 200);
  EXPECT_NE(loader->text().find("examples/jsm/loaders/GLTFLoader.js"), std::string::npos);
  EXPECT_EQ(get(s.port(), "/three/three.module.js")->status(), 200);
  auto model = get(s.port(), "/models/right.glb");
  EXPECT_EQ(model->status(), 200);
  EXPECT_NE(model->text().find("Content-Type: model/gltf-binary"), std::string::npos);
}

TEST(WebServer, AReaderThatKeepsUpGetsEveryFrameInOrder) {
  test::Assets a;
  WebServer s(test::options(a));
  RawConn c(s.port());
  c.send("GET /events HTTP/1.1\r\nHost: x\r\n\r\n");
  // Frames pushed before the reader connected are not its business: wait for the hello.
  c.read_until([](const std::string& t) { return t.find("event: meta") != std::string::npos; });
  ASSERT_NE(c.text().find("event: meta\ndata: {\"title\":\"t\"}"), std::string::npos) << c.text();
  for (int n = 0; n < 200; ++n) {
    s.push("{\"n\":" + std::to_string(n) + "}");
    if (n % 20 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  c.read_until([](const std::string& t) { return t.find("{\"n\":199}") != std::string::npos; });
  std::size_t at = 0;
  for (int n = 0; n < 200; ++n) {
    const auto next = c.text().find("data: {\"n\":" + std::to_string(n) + "}", at);
    ASSERT_NE(next, std::string::npos) << "frame " << n << " missing or out of order";
    at = next;
  }
  EXPECT_EQ(s.stats().dropped, 0u);
}

TEST(WebServer, AViewerThatReadsNothingDropsForItselfIsClosedAndNeverStallsPush) {
  test::Assets a;
  WebServerOptions o = test::options(a, 64);
  o.stream_stall_s = 1;
  WebServer s(o);
  // A socket with a tiny receive buffer that asks for the stream, then never reads.
  RawConn stuck(s.port(), "127.0.0.1", 4096);
  stuck.send("GET /events HTTP/1.1\r\nHost: x\r\n\r\n");
  ASSERT_TRUE(wait_for([&] { return s.stats().clients == 1; }));
  // 600-byte frames: the stuck socket's buffers fill after a few dozen.
  const std::string pad(600, 'x');
  // push() never touches a socket: if it waited for the stuck viewer, this
  // loop would hang (no wall-clock bound here: the machine may be busy).
  for (int n = 0; n < 5000; ++n) {
    s.push("{\"n\":" + std::to_string(n) + ",\"pad\":\"" + pad + "\"}");
    if (n % 50 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  // Taking nothing, it is closed; the frames it missed are its own drops.
  ASSERT_TRUE(wait_for([&] {
    s.push("{\"keep\":1,\"pad\":\"" + pad + "\"}");
    return s.stats().clients == 0;
  })) << "a stream that takes nothing still holds its slot";
  EXPECT_GT(s.stats().dropped, 0u);
  // A healthy viewer still gets the newest frames.
  RawConn c(s.port());
  c.send("GET /events HTTP/1.1\r\nHost: x\r\n\r\n");
  ASSERT_TRUE(wait_for([&] { return s.stats().clients == 1; }));
  s.push("{\"n\":5000}");
  c.read_until([](const std::string& t) { return t.find("{\"n\":5000}") != std::string::npos; });
  EXPECT_NE(c.text().find("{\"n\":5000}"), std::string::npos);
}

TEST(WebServer, AnEventStreamWithNothingToSayKeepsItsConnectionAlive) {
  test::Assets a;
  WebServer s(test::options(a));
  RawConn c(s.port());
  c.send("GET /events HTTP/1.1\r\nHost: x\r\n\r\n");
  // No frame at all: the stream sends comments so a closed browser is found.
  EXPECT_FALSE(
      c.read_until([](const std::string& t) { return t.find(": idle") != std::string::npos; }));
  EXPECT_NE(c.text().find(": idle"), std::string::npos);
}

}  // namespace
}  // namespace glovebridge::hal::outputs
