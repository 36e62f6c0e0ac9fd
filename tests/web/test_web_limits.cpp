// What one client can take from the web server is bounded (issue 27,
// must-hold 1): a request's header by size and by line count, the time to
// send it (a slow trickler is cut), event streams and connections from one
// address. Each test waits for the event it expects, with a generous bound.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "glovebridge/hal/outputs/web_server.hpp"
#include "raw_http.hpp"
#include "web_test_support.hpp"

namespace glovebridge::hal::outputs {
namespace {

using test::get;
using test::RawConn;
using test::wait_for;

// A server's options on any free port over a throw-away asset folder.
class WebLimits : public ::testing::Test {
 protected:
  test::Assets a;
  WebServerOptions o = test::options(a);
};

TEST_F(WebLimits, AHeaderLargerThanAConnectionsMemoryIs431AndClosed) {
  WebServer s(o);
  RawConn c(s.port());
  // 2,000 lines of 40 bytes: 80 kB, more than the 36 kB a connection may hold.
  std::string req = "GET / HTTP/1.1\r\nHost: x\r\n";
  for (int i = 0; i < 2000; ++i) req += "X-Pad-" + std::to_string(i) + ": 0123456789012345678\r\n";
  c.send(req + "\r\n");  // may fail part-way: the server closes once it has refused
  EXPECT_TRUE(c.read_to_close());
  EXPECT_EQ(c.status(), 431) << c.text().substr(0, 200);
  EXPECT_EQ(get(s.port(), "/")->status(), 200) << "the server still answers";
}

TEST_F(WebLimits, TooManyHeaderLinesIs431) {
  WebServer s(o);
  std::string headers;
  for (int i = 0; i < 100; ++i) headers += "X" + std::to_string(i) + ": y\r\n";  // 1 kB
  EXPECT_EQ(get(s.port(), "/", headers)->status(), 431);
  headers.clear();
  for (int i = 0; i < 40; ++i) headers += "X" + std::to_string(i) + ": y\r\n";
  EXPECT_EQ(get(s.port(), "/", headers)->status(), 200);
}

TEST_F(WebLimits, ASlowTricklerIsCutAtTheHeaderDeadline) {
  o.header_timeout_s = 1;
  WebServer s(o);
  RawConn c(s.port());
  c.send("GET / HTTP/1.1\r\n");
  // One byte of a header line every 100 ms: never idle, never finished.
  bool closed = false;
  for (int i = 0; i < 600 && !closed; ++i) {
    closed = !c.send("X") ||
             c.read_until([](const std::string&) { return false; }, std::chrono::seconds(0));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(closed) << "a trickler kept its connection for a minute";
  EXPECT_GE(s.stats().cut, 1u);
}

TEST_F(WebLimits, AnIdleConnectionIsCutToo) {
  o.header_timeout_s = 1;
  WebServer s(o);
  RawConn c(s.port());
  EXPECT_TRUE(c.read_to_close());
  EXPECT_TRUE(wait_for([&] { return s.stats().open == 0; }));
}

TEST_F(WebLimits, EventStreamsFromOneAddressAreCappedNotOthers) {
  o.max_clients = 8;
  o.streams_per_address = 3;
  WebServer s(o);
  std::vector<std::unique_ptr<RawConn>> held;
  for (int i = 0; i < 3; ++i) {
    held.push_back(std::make_unique<RawConn>(s.port()));
    held.back()->send("GET /events HTTP/1.1\r\nHost: x\r\n\r\n");
  }
  ASSERT_TRUE(wait_for([&] { return s.stats().clients == 3; }));
  auto fourth = get(s.port(), "/events");
  EXPECT_EQ(fourth->status(), 503);
  EXPECT_NE(fourth->text().find("from this address"), std::string::npos);
  // Another machine (here another loopback address) still gets a stream.
  RawConn other(s.port(), "127.0.0.2");
  other.send("GET /events HTTP/1.1\r\nHost: x\r\n\r\n");
  other.read_until([](const std::string& t) { return t.find("event: meta") != std::string::npos; });
  EXPECT_EQ(other.status(), 200);
}

TEST_F(WebLimits, ConnectionsFromOneAddressAreCappedNotOthers) {
  o.connections_per_address = 4;
  WebServer s(o);
  std::vector<std::unique_ptr<RawConn>> idle;
  for (int i = 0; i < 4; ++i) idle.push_back(std::make_unique<RawConn>(s.port()));
  ASSERT_TRUE(wait_for([&] { return s.stats().open == 4; }));
  // The fifth from the same address is closed at once, with nothing said.
  RawConn fifth(s.port());
  fifth.send("GET / HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_TRUE(fifth.read_to_close());
  EXPECT_EQ(fifth.text(), "");
  EXPECT_EQ(get(s.port(), "/", "", "127.0.0.2")->status(), 200);
}

}  // namespace
}  // namespace glovebridge::hal::outputs
