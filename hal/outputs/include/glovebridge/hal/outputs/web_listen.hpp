#pragma once
// The web view's listening socket, bound by the project rather than by the
// HTTP library so that what happens is said exactly (issue 27, must-hold 2):
// no SO_REUSEPORT, so a port another program (a second bridge) listens on is
// refused with EADDRINUSE named as such; the addresses printed are the ones
// bound (each of this machine's addresses for a wildcard such as 0.0.0.0).
#include <string>
#include <vector>

namespace glovebridge::hal::outputs {

// "HOST:PORT" (or ":PORT", or "PORT", or "[V6]:PORT") into host and port;
// throws std::invalid_argument with the reason.
void parse_listen(const std::string& text, std::string& host, int& port);

struct BoundSocket {
  int fd = -1;                          // listening, non-blocking, close-on-exec
  int port = 0;                         // the port bound (the kernel's choice for port 0)
  bool loopback = false;                // only this machine can connect
  bool wildcard = false;                // 0.0.0.0 or ::: every address of the machine
  std::vector<std::string> urls;        // http://ADDR:PORT/ for each address a viewer can use
  std::vector<std::string> interfaces;  // the network interface of each (wildcard only)
};

// Binds and listens on host:port; throws std::runtime_error saying which
// address and why (in use, not an address of this machine, no permission).
BoundSocket bind_listening(const std::string& host, int port);

}  // namespace glovebridge::hal::outputs
