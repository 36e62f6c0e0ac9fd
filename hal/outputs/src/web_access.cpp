#include "glovebridge/hal/outputs/web_access.hpp"

#include <arpa/inet.h>
#include <sys/random.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace glovebridge::hal::outputs {

std::string new_access_token() {
  std::uint8_t bytes[16];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw std::runtime_error(std::string("web view: getrandom: ") + std::strerror(errno));
    got += static_cast<std::size_t>(n);
  }
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (const std::uint8_t b : bytes) {
    out += kHex[b >> 4];
    out += kHex[b & 15];
  }
  return out;
}

bool same_secret(std::string_view a, std::string_view b) {
  // Every byte of the longer is looked at whatever matched before, so the
  // time says nothing about how much of a guess was right.
  const std::size_t n = a.size() > b.size() ? a.size() : b.size();
  volatile std::uint8_t diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t x = i < a.size() ? static_cast<std::uint8_t>(a[i]) : 0;
    const std::uint8_t y = i < b.size() ? static_cast<std::uint8_t>(b[i]) : 0;
    diff = static_cast<std::uint8_t>(diff | (x ^ y));
  }
  return diff == 0;
}

std::string token_problem(std::string_view t) {
  if (t.size() < 16 || t.size() > 128) return "an access token is 16 to 128 characters";
  for (const char c : t) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return "an access token has only letters, digits, '_' and '-'";
  }
  return {};
}

namespace {

// 127.0.0.0/8, localhost, [::1], with or without a port.
bool loopback_host(std::string_view h) {
  if (h.starts_with("[::1]")) return h.size() == 5 || h[5] == ':';
  const std::string name(h.substr(0, h.find(':')));
  in_addr a{};  // a whole IPv4 address (not 127.0.0.1.example.com)
  return name == "localhost" ||
         (::inet_pton(AF_INET, name.c_str(), &a) == 1 && (ntohl(a.s_addr) >> 24) == 127);
}

}  // namespace

std::string cross_origin_problem(const char* origin, const char* host, const char* fetch_site,
                                 bool token_checked) {
  if (fetch_site && std::string_view(fetch_site) != "same-origin" &&
      std::string_view(fetch_site) != "none")
    return std::string("a request from another site (Sec-Fetch-Site: ") + fetch_site + ")";
  if (origin && (!host || std::string_view(origin) != "http://" + std::string(host)))
    return std::string("a request from another origin (") + origin + ", not http://" +
           (host ? host : "") + ")";
  if (!token_checked && !(host && loopback_host(host)))
    return std::string("without an access token only a loopback Host is served (Host: ") +
           (host ? host : "none") + ")";
  return "";
}

}  // namespace glovebridge::hal::outputs
