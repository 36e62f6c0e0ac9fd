#pragma once
// What the board's page may ask of the bridge (issue 27, must-hold 3): the
// button's calibration, step by step. The web server's thread posts a
// request; the main loop takes the requests between turns and hands them to
// BoardIo (start, next, abort: the button's presses, and a stop), then
// publishes where the calibration is, as JSON, for the page to show:
//   {"running":true,"step":2,"steps":5,"phase":"waiting","prompt":"...",
//    "error":"","outcome":"...","hands":[{"hand":"right","gain":[5],"offset":[5]}]}
// (`outcome`: how the last calibration ended, `hands`: its result when it
// was applied). Nothing here touches a stored calibration: a finished one is
// applied and stored by HandRun (atomically, only when it compiles), a failed
// or stopped one changes nothing.
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "board_io.hpp"

namespace glovebridge::bridge {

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

 private:
  static constexpr std::size_t kMaxWaiting = 4;  // a loop turns every 100 ms at most
  mutable std::mutex m_;
  std::vector<Request> waiting_;
  std::string state_ = "{\"running\":false}";
  bool running_ = false;
};

// The main loop's side of it (main.cpp), kept out of the loop's body.

// Runs the page's requests on `io`, as the button's presses would be.
void run_page_requests(BoardActions& actions, BoardIo& io, std::uint64_t now_us);

std::string calibration_state_json(const BoardIo::State& st,
                                   const std::vector<AppliedCalibration>& applied);

}  // namespace glovebridge::bridge
