// Honest exposure (issue 27, must-hold 2): a port in use is refused, the
// address printed is the one bound (each of the machine's for 0.0.0.0), and
// beyond loopback every page, stream and counter needs the access token.
#include <gtest/gtest.h>
#include <ifaddrs.h>
#include <net/if.h>

#include <algorithm>
#include <string>
#include <vector>

#include "glovebridge/hal/outputs/web_access.hpp"
#include "glovebridge/hal/outputs/web_server.hpp"
#include "raw_http.hpp"
#include "web_test_support.hpp"

namespace glovebridge::hal::outputs {
namespace {

using test::get;
using test::RawConn;

// A server's options on any free port over a throw-away asset folder.
class WebExposure : public ::testing::Test {
 protected:
  test::Assets a;
  WebServerOptions o = test::options(a);
};

TEST_F(WebExposure, APortInUseIsRefusedWithItsReason) {
  WebServer first(o);
  WebServerOptions again = o;
  again.port = first.port();
  try {
    WebServer second(again);
    FAIL() << "a second server bound the same port";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("127.0.0.1:" + std::to_string(first.port())), std::string::npos) << m;
    EXPECT_NE(m.find("in use"), std::string::npos) << m;
  }
  EXPECT_EQ(get(first.port(), "/")->status(), 200) << "the first one still serves";
}

TEST_F(WebExposure, NotAnAddressHereIsSaid) {
  o.host = "192.0.2.254";  // TEST-NET-1: no machine has it
  try {
    WebServer s(o);
    FAIL() << "bound an address this machine does not have";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not an address of this machine"), std::string::npos)
        << e.what();
  }
}

TEST_F(WebExposure, LoopbackPrintsTheAddressBoundAndNeedsNoToken) {
  o.host = "127.0.0.1";
  WebServer s(o);
  EXPECT_EQ(s.url(), "http://127.0.0.1:" + std::to_string(s.port()) + "/");
  EXPECT_EQ(s.urls().size(), 1u);
  EXPECT_TRUE(s.loopback_only());
  EXPECT_TRUE(s.token().empty());
  EXPECT_EQ(get(s.port(), "/")->status(), 200);
}

TEST_F(WebExposure, EveryAddressIsPrintedForTheWildcard) {
  o.host = "0.0.0.0";
  WebServer s(o);
  EXPECT_FALSE(s.loopback_only());
  // Each IPv4 address of an interface that is up, and nothing else.
  std::vector<std::string> want;
  ifaddrs* list = nullptr;
  ASSERT_EQ(::getifaddrs(&list), 0);
  for (const ifaddrs* i = list; i; i = i->ifa_next) {
    if (!i->ifa_addr || i->ifa_addr->sa_family != AF_INET || !(i->ifa_flags & IFF_UP)) continue;
    char h[64];
    ::inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(i->ifa_addr)->sin_addr, h, sizeof h);
    want.push_back("http://" + std::string(h) + ":" + std::to_string(s.port()) + "/");
  }
  ::freeifaddrs(list);
  EXPECT_EQ(s.urls(), want);
  EXPECT_NE(std::find(s.urls().begin(), s.urls().end(),
                      "http://127.0.0.1:" + std::to_string(s.port()) + "/"),
            s.urls().end());
}

TEST_F(WebExposure, BeyondLoopbackEveryRequestNeedsTheToken) {
  o.host = "0.0.0.0";
  WebServer s(o);
  ASSERT_TRUE(s.token_made());
  const std::string t = s.token();
  EXPECT_EQ(t.size(), 32u);
  EXPECT_EQ(token_problem(t), "");
  std::string wrong = t;
  wrong.back() = wrong.back() == 'a' ? 'b' : 'a';
  for (const char* path : {"/", "/app.js", "/three/three.module.js", "/events", "/stats"}) {
    EXPECT_EQ(get(s.port(), path)->status(), 401) << path;
    EXPECT_EQ(get(s.port(), std::string(path) + "?token=" + wrong)->status(), 401) << path;
    EXPECT_EQ(get(s.port(), path, "Cookie: glovebridge_token=" + wrong + "\r\n")->status(), 401)
        << path;
    EXPECT_EQ(get(s.port(), path, "Authorization: Bearer " + t.substr(1) + "\r\n")->status(), 401)
        << path;
  }
  // The address printed (?token=) opens the page and leaves a cookie for the rest.
  auto page = get(s.port(), "/?token=" + t);
  EXPECT_EQ(page->status(), 200);
  EXPECT_NE(page->text().find("Set-Cookie: glovebridge_token=" + t +
                              "; Path=/; HttpOnly; SameSite=Strict"),
            std::string::npos)
      << page->text().substr(0, 400);
  const std::string cookie = "Cookie: glovebridge_token=" + t + "\r\n";
  EXPECT_EQ(get(s.port(), "/app.js", cookie)->status(), 200);
  EXPECT_EQ(get(s.port(), "/stats", "Authorization: Bearer " + t + "\r\n")->status(), 200);
  RawConn stream(s.port());
  stream.send("GET /events HTTP/1.1\r\nHost: x\r\n" + cookie + "\r\n");
  stream.read_until(
      [](const std::string& x) { return x.find("event: meta") != std::string::npos; });
  EXPECT_EQ(stream.status(), 200);
}

TEST_F(WebExposure, AGivenTokenIsCheckedOnLoopbackToo) {
  o.token = "board-file-token-0123";
  WebServer s(o);
  EXPECT_FALSE(s.token_made());
  EXPECT_EQ(get(s.port(), "/")->status(), 401);
  EXPECT_EQ(get(s.port(), "/?token=board-file-token-0123")->status(), 200);
}

TEST(WebAccess, SameSecretComparesEveryByte) {
  EXPECT_TRUE(same_secret("abcdef0123456789", "abcdef0123456789"));
  EXPECT_FALSE(same_secret("abcdef0123456789", "abcdef012345678"));
  EXPECT_FALSE(same_secret("abcdef012345678", "abcdef0123456789"));
  EXPECT_FALSE(same_secret("xbcdef0123456789", "abcdef0123456789"));
  EXPECT_FALSE(same_secret("abcdef0123456789", "abcdef012345678x"));
  EXPECT_FALSE(same_secret("", "a"));
  EXPECT_NE(new_access_token(), new_access_token());
}

TEST(WebAccess, ATokenIsCheckedForWhatGoesInAnAddress) {
  EXPECT_EQ(token_problem("0123456789abcdef"), "");
  EXPECT_NE(token_problem("short"), "");
  EXPECT_NE(token_problem("has a space in it!"), "");
  EXPECT_NE(token_problem("semi;colon;cookie-breaker"), "");
}

}  // namespace
}  // namespace glovebridge::hal::outputs
