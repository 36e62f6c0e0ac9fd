#pragma once
// A plain-socket HTTP client for the web server's tests: it sends exactly the
// bytes given (a broken or hostile request too) and reads what comes back,
// from any loopback source address (127.0.0.2 is "another machine" for the
// server's per-address limits). Waits are bounded generously and end on the
// event awaited, never on a short timer.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>

namespace glovebridge::hal::outputs::test {

class RawConn {
 public:
  explicit RawConn(int port, const char* from = "127.0.0.1", int rcvbuf = 0) {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (rcvbuf > 0) ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
    sockaddr_in src{};
    src.sin_family = AF_INET;
    ::inet_pton(AF_INET, from, &src.sin_addr);
    ::bind(fd_, reinterpret_cast<sockaddr*>(&src), sizeof src);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~RawConn() {
    if (fd_ >= 0) ::close(fd_);
  }
  RawConn(const RawConn&) = delete;
  RawConn& operator=(const RawConn&) = delete;

  bool connected() const { return connected_; }
  bool send(const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }
  // Reads until `enough(text so far)`, the server closes, or `bound` passes.
  // True if the server closed the connection.
  bool read_until(const std::function<bool(const std::string&)>& enough,
                  std::chrono::seconds bound = std::chrono::seconds(60)) {
    const auto end = std::chrono::steady_clock::now() + bound;
    char buf[8192];
    while (!enough(got_)) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            end - std::chrono::steady_clock::now())
                            .count();
      if (left <= 0) return false;
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) return true;
      got_.append(buf, static_cast<std::size_t>(n));
    }
    return false;
  }
  bool read_to_close(std::chrono::seconds bound = std::chrono::seconds(60)) {
    return read_until([](const std::string&) { return false; }, bound);
  }
  const std::string& text() const { return got_; }
  int status() const {  // of the first reply: "HTTP/1.1 200 OK"
    return got_.size() > 12 ? std::atoi(got_.c_str() + 9) : 0;
  }
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  bool connected_ = false;
  std::string got_;
};

// GET path (with extra header lines, each ending "\r\n") on a connection of
// its own that asks to be closed; the whole reply is read.
inline std::unique_ptr<RawConn> get(int port, const std::string& path,
                                    const std::string& headers = "",
                                    const char* from = "127.0.0.1") {
  auto c = std::make_unique<RawConn>(port, from);
  c->send("GET " + path + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n" + headers + "\r\n");
  c->read_to_close();
  return c;
}

}  // namespace glovebridge::hal::outputs::test
