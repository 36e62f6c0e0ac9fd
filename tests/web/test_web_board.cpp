// The board's page on the server side (issue 27, must-hold 3), over real
// sockets: actions are POSTs that need the token and the page's own origin,
// reach the main loop's mailbox only when they can apply, and the recordings
// are served read-only from their folder, nothing outside it (raw paths that a
// browser would normalise away are sent as they are).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "glovebridge/hal/board_actions.hpp"
#include "glovebridge/hal/outputs/web_access.hpp"
#include "glovebridge/hal/outputs/web_recordings.hpp"
#include "glovebridge/hal/outputs/web_server.hpp"
#include "raw_http.hpp"
#include "web_test_support.hpp"

namespace glovebridge::hal::outputs {
namespace {

using test::get;
using test::RawConn;

// POST path with the header lines given (each ending "\r\n"); the whole reply.
std::unique_ptr<RawConn> post(int port, const std::string& path, const std::string& headers) {
  auto c = std::make_unique<RawConn>(port);
  c->send("POST " + path + " HTTP/1.1\r\n" + headers +
          "Connection: close\r\nContent-Length: 0\r\n\r\n");
  c->read_to_close();
  return c;
}

std::string host(const WebServer& s) {
  return "Host: 127.0.0.1:" + std::to_string(s.port()) + "\r\n";
}

TEST(WebBoard, AnActionIsQueuedOnlyWhenItCanApply) {
  test::Assets a;
  auto opt = test::options(a);
  opt.board = std::make_shared<BoardActions>();
  WebServer s(opt);
  const std::string page =
      host(s) + "Origin: http://127.0.0.1:" + std::to_string(s.port()) + "\r\n";
  EXPECT_EQ(post(s.port(), "/calibration/next", page)->status(), 409);  // none running
  EXPECT_EQ(post(s.port(), "/calibration/start", page)->status(), 202);
  EXPECT_EQ(post(s.port(), "/calibration/start", page)->status(), 409);  // the first is waiting
  EXPECT_EQ(post(s.port(), "/calibration/next", page)->status(), 202);
  EXPECT_EQ(post(s.port(), "/calibration/jump", page)->status(), 404);
  const auto taken = opt.board->take();
  ASSERT_EQ(taken.size(), 2u);
  EXPECT_EQ(taken[0], BoardActions::Request::start);
  EXPECT_EQ(taken[1], BoardActions::Request::next);
  // The state the main loop publishes is what GET /calibration says.
  opt.board->publish("{\"running\":true,\"step\":2}", true);
  EXPECT_NE(get(s.port(), "/calibration")->text().find("{\"running\":true,\"step\":2}"),
            std::string::npos);
  EXPECT_EQ(post(s.port(), "/calibration/abort", page)->status(), 202);
}

TEST(WebBoard, ActionsAreRefusedFromAnotherOriginWithoutTheTokenOrByGet) {
  test::Assets a;
  auto opt = test::options(a);
  opt.board = std::make_shared<BoardActions>();
  {
    WebServer s(opt);  // loopback, no token: origin and Host are what guard it
    const auto other =
        post(s.port(), "/calibration/start", host(s) + "Origin: http://evil.example\r\n");
    EXPECT_EQ(other->status(), 403);
    EXPECT_NE(other->text().find("another origin"), std::string::npos) << other->text();
    EXPECT_EQ(
        post(s.port(), "/calibration/start", host(s) + "Sec-Fetch-Site: cross-site\r\n")->status(),
        403);
    // A rebound DNS name pointing at 127.0.0.1: its own origin, not a loopback Host.
    EXPECT_EQ(post(s.port(), "/calibration/start",
                   "Host: evil.example\r\nOrigin: http://evil.example\r\n")
                  ->status(),
              403);
    EXPECT_EQ(get(s.port(), "/calibration/start")->status(), 405);
    EXPECT_TRUE(opt.board->take().empty());
  }
  opt.token = "0123456789abcdef0123456789abcdef";
  WebServer s(opt);
  EXPECT_EQ(post(s.port(), "/calibration/start", host(s))->status(), 401);
  EXPECT_EQ(post(s.port(), "/calibration/start",
                 host(s) + "Authorization: Bearer wrongwrongwrongwrong\r\n")
                ->status(),
            401);
  EXPECT_TRUE(opt.board->take().empty());
  EXPECT_EQ(
      post(s.port(), "/calibration/start", host(s) + "Authorization: Bearer " + opt.token + "\r\n")
          ->status(),
      202);
}

TEST(WebBoard, WithoutACalibrationTheActionsAreNotFound) {
  test::Assets a;
  WebServer s(test::options(a));  // glovectl view: no board behind it
  EXPECT_EQ(post(s.port(), "/calibration/start", host(s))->status(), 404);
  EXPECT_NE(get(s.port(), "/calibration")->text().find("{\"available\":false}"), std::string::npos);
}

TEST(WebBoard, CrossOriginRules) {
  EXPECT_EQ(cross_origin_problem(nullptr, "127.0.0.1:8075", nullptr, false), "");  // a program
  EXPECT_EQ(cross_origin_problem("http://127.0.0.1:8075", "127.0.0.1:8075", "same-origin", false),
            "");
  EXPECT_EQ(cross_origin_problem(nullptr, "localhost:8075", nullptr, false), "");
  EXPECT_EQ(cross_origin_problem(nullptr, "[::1]:8075", nullptr, false), "");
  EXPECT_NE(cross_origin_problem(nullptr, "127.0.0.1.evil.example:8075", nullptr, false), "");
  EXPECT_NE(cross_origin_problem("http://127.0.0.1:8076", "127.0.0.1:8075", nullptr, false), "");
  EXPECT_NE(cross_origin_problem(nullptr, "127.0.0.1:8075", "same-site", false), "");
  EXPECT_NE(cross_origin_problem(nullptr, nullptr, nullptr, false), "");
  // With a token, any Host the board answers to (its Wi-Fi address).
  EXPECT_EQ(cross_origin_problem("http://192.0.2.2:8075", "192.0.2.2:8075", nullptr, true), "");
}

struct Folder {
  test::Assets assets;
  std::filesystem::path rec = assets.dir / "recordings";
  Folder() {
    std::filesystem::create_directories(rec / "sub");
    std::ofstream(rec / "grip.csv") << "t,thumb_cmc\n0,1\n";
    std::ofstream(rec / ".hidden") << "x";
    std::ofstream(assets.dir / "secret.txt") << "outside";
    std::filesystem::create_symlink(assets.dir / "secret.txt", rec / "link.csv");
    ::mkfifo((rec / "fifo.csv").c_str(), 0600);  // would block a reader
  }
};

TEST(WebBoard, RecordingsAreListedAndServedReadOnly) {
  Folder f;
  auto opt = test::options(f.assets);
  opt.recordings_dir = f.rec.string();
  WebServer s(opt);
  const auto list = get(s.port(), "/recordings");
  EXPECT_EQ(list->status(), 200);
  EXPECT_NE(list->text().find("\"files\":[{\"name\":\"grip.csv\",\"size\":16,"), std::string::npos)
      << list->text();
  for (const char* hidden : {"link.csv", "fifo.csv", ".hidden", "\"sub\""})
    EXPECT_EQ(list->text().find(hidden), std::string::npos) << hidden;
  const auto file = get(s.port(), "/recordings/grip.csv");
  EXPECT_EQ(file->status(), 200);
  EXPECT_NE(file->text().find("Content-Disposition: attachment; filename=\"grip.csv\""),
            std::string::npos);
  EXPECT_NE(file->text().find("\r\n\r\nt,thumb_cmc\n0,1\n"), std::string::npos);
  RawConn put(s.port());
  put.send("PUT /recordings/grip.csv HTTP/1.1\r\nHost: x\r\nContent-Length: 1\r\n\r\nx");
  put.read_until([](const std::string& t) { return t.find("\r\n\r\n") != std::string::npos; });
  EXPECT_EQ(put.status(), 405);
}

TEST(WebBoard, NothingOutsideTheRecordingsFolderIsServed) {
  Folder f;
  auto opt = test::options(f.assets);
  opt.recordings_dir = f.rec.string();
  WebServer s(opt);
  for (const char* path :
       {"/recordings/../secret.txt", "/recordings/..%2fsecret.txt",
        "/recordings/%2e%2e%2fsecret.txt", "/recordings/sub/../../secret.txt",
        "/recordings/link.csv", "/recordings/fifo.csv", "/recordings/.hidden", "/recordings/sub",
        "/recordings/", "/recordings/%00grip.csv", "/recordings//etc/passwd"}) {
    const auto r = get(s.port(), path);
    EXPECT_TRUE(r->status() == 400 || r->status() == 404) << path << ": " << r->status();
    EXPECT_EQ(r->text().find("outside"), std::string::npos) << path;
  }
  EXPECT_EQ(RecordingsDir::name_problem("grip.csv"), "");
  EXPECT_NE(RecordingsDir::name_problem(".."), "");
  EXPECT_NE(RecordingsDir::name_problem("a/b"), "");
  EXPECT_NE(RecordingsDir::name_problem(std::string(129, 'a')), "");
}

TEST(WebBoard, WithoutARecordingsFolderTheListSaysWhy) {
  test::Assets a;
  WebServer s(test::options(a));
  const auto list = get(s.port(), "/recordings");
  EXPECT_NE(list->text().find("no recordings folder"), std::string::npos) << list->text();
  EXPECT_EQ(get(s.port(), "/recordings/grip.csv")->status(), 404);
}

}  // namespace
}  // namespace glovebridge::hal::outputs
