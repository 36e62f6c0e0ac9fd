#include "glovebridge/hal/outputs/web_listen.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace glovebridge::hal::outputs {
namespace {

std::string numeric(const sockaddr* sa, socklen_t len) {
  char host[NI_MAXHOST] = "";
  if (::getnameinfo(sa, len, host, sizeof host, nullptr, 0, NI_NUMERICHOST) != 0) return "?";
  return host;
}

std::string url_of(const std::string& addr, int port) {
  const bool v6 = addr.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + addr + "]" : addr) + ":" + std::to_string(port) + "/";
}

bool is_loopback(const sockaddr* sa) {
  if (sa->sa_family == AF_INET) {
    const auto* a = reinterpret_cast<const sockaddr_in*>(sa);
    return (ntohl(a->sin_addr.s_addr) >> 24) == 127;
  }
  if (sa->sa_family == AF_INET6) {
    const auto* a = reinterpret_cast<const sockaddr_in6*>(sa);
    if (IN6_IS_ADDR_LOOPBACK(&a->sin6_addr)) return true;
    return IN6_IS_ADDR_V4MAPPED(&a->sin6_addr) && a->sin6_addr.s6_addr[12] == 127;
  }
  return false;
}

bool is_wildcard(const sockaddr* sa) {
  if (sa->sa_family == AF_INET)
    return reinterpret_cast<const sockaddr_in*>(sa)->sin_addr.s_addr == htonl(INADDR_ANY);
  if (sa->sa_family == AF_INET6)
    return IN6_IS_ADDR_UNSPECIFIED(&reinterpret_cast<const sockaddr_in6*>(sa)->sin6_addr);
  return false;
}

// Every address a viewer can reach a wildcard socket on: the machine's
// interfaces that are up, of the socket's family (an IPv6 socket on :: takes
// IPv4 too unless the system says v6only; listing both families is then right).
void add_interface_urls(int family, int port, BoundSocket& b) {
  ifaddrs* list = nullptr;
  if (::getifaddrs(&list) != 0) return;
  for (const ifaddrs* i = list; i; i = i->ifa_next) {
    if (!i->ifa_addr || !(i->ifa_flags & IFF_UP)) continue;
    const int f = i->ifa_addr->sa_family;
    if (f != AF_INET && !(f == AF_INET6 && family == AF_INET6)) continue;
    const socklen_t len = f == AF_INET ? sizeof(sockaddr_in) : sizeof(sockaddr_in6);
    std::string a = numeric(i->ifa_addr, len);
    if (a.find('%') != std::string::npos) continue;  // link-local with a zone: not for a browser
    b.urls.push_back(url_of(a, port));
    b.interfaces.push_back(i->ifa_name);
  }
  ::freeifaddrs(list);
}

}  // namespace

void parse_listen(const std::string& text, std::string& host, int& port) {
  std::string h = host, p = text;
  const auto colon = text.rfind(':');
  if (colon != std::string::npos) {
    h = text.substr(0, colon);
    p = text.substr(colon + 1);
    if (h.size() >= 2 && h.front() == '[' && h.back() == ']') h = h.substr(1, h.size() - 2);
    if (h.empty()) h = "127.0.0.1";
  }
  char* end = nullptr;
  const long v = p.empty() ? -1 : std::strtol(p.c_str(), &end, 10);
  if (p.empty() || *end != '\0' || v < 0 || v > 65535)
    throw std::invalid_argument("listen address '" + text +
                                "': expected HOST:PORT with PORT 0..65535");
  host = h;
  port = static_cast<int>(v);
}

BoundSocket bind_listening(const std::string& host, int port) {
  const std::string where =
      (host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* res = nullptr;
  const std::string service = std::to_string(port);
  if (const int e = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &res); e != 0)
    throw std::runtime_error("web view: cannot listen on " + where + ": " + ::gai_strerror(e));
  BoundSocket b;
  const int family = res->ai_family;
  b.fd = ::socket(family, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  int err = b.fd < 0 ? errno : 0;
  if (b.fd >= 0) {
    // SO_REUSEADDR only lets a restarted bridge bind while the old one's
    // connections linger in TIME_WAIT; Linux still refuses a port another
    // socket listens on. SO_REUSEPORT, which would share it, is never set.
    const int one = 1;
    ::setsockopt(b.fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (::bind(b.fd, res->ai_addr, res->ai_addrlen) != 0 || ::listen(b.fd, 64) != 0) err = errno;
  }
  b.loopback = is_loopback(res->ai_addr);
  b.wildcard = is_wildcard(res->ai_addr);
  ::freeaddrinfo(res);
  if (err != 0) {
    if (b.fd >= 0) ::close(b.fd);
    const std::string why = err == EADDRINUSE      ? "the port is in use (another glovebridge or "
                                                     "glovectl view?): stop it or choose --listen "
                                                     "HOST:OTHER_PORT"
                            : err == EADDRNOTAVAIL ? "not an address of this machine"
                            : err == EACCES        ? "no permission (ports below 1024 need root)"
                                                   : std::strerror(err);
    throw std::runtime_error("web view: cannot listen on " + where + ": " + why);
  }
  sockaddr_storage got{};
  socklen_t len = sizeof got;
  ::getsockname(b.fd, reinterpret_cast<sockaddr*>(&got), &len);
  const auto* sa = reinterpret_cast<const sockaddr*>(&got);
  b.port = ntohs(got.ss_family == AF_INET6 ? reinterpret_cast<const sockaddr_in6*>(sa)->sin6_port
                                           : reinterpret_cast<const sockaddr_in*>(sa)->sin_port);
  if (b.wildcard) add_interface_urls(family, b.port, b);
  if (b.urls.empty()) {
    b.urls.push_back(url_of(numeric(sa, len), b.port));
    b.interfaces.emplace_back();
  }
  return b;
}

}  // namespace glovebridge::hal::outputs
