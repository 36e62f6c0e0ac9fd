#pragma once
// What a remote control of the board (the board's web page, issue 27) may ask
// of the bridge's board I/O: the button's calibration, step by step. A server
// thread posts a request; the bridge's main loop takes the requests between
// turns, hands them to its BoardIo (start, next, abort: the button's presses
// and a stop; bridge/page_requests.hpp) and publishes where the calibration
// is, as JSON, for the page to show:
//   {"running":true,"step":2,"steps":5,"phase":"waiting","prompt":"...",
//    "error":"","outcome":"...","hands":[{"hand":"right","gain":[5],"offset":[5]}]}
// (`outcome`: how the last calibration ended, `hands`: its result when it
// was applied). Nothing here touches a stored calibration: a finished one is
// applied and stored by the bridge's HandRun (atomically, only when it
// compiles), a failed or stopped one changes nothing.
// It lives in the HAL's common part because the web sink (hal/outputs) posts
// to it and the bridge (above the HAL) serves it; neither includes the other.
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

namespace glovebridge::hal {

class BoardActions {
 public:
  enum class Request { start, next, abort };
  // From the server's thread: "" when queued, else why not (the calibration
  // is or is not running, by the last state published; too many waiting).
  std::string post(Request r);
  // From the main loop: the requests since the last call, in order.
  std::vector<Request> take();
  void publish(std::string state_json, bool running);
  std::string state_json() const;
  // Whether the last state published had a calibration running.
  bool running() const;

 private:
  static constexpr std::size_t kMaxWaiting = 4;  // a loop turns every 100 ms at most
  mutable std::mutex m_;
  std::vector<Request> waiting_;
  std::string state_ = "{\"running\":false}";
  bool running_ = false;
};

}  // namespace glovebridge::hal
