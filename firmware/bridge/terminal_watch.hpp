#pragma once
// SIGHUP means two things to the bridge: "reload the model" from a service
// manager or `kill -HUP`, and "your terminal is gone" from the kernel when the
// terminal it runs in hangs up (a closed window, a dropped ssh session). This
// tells them apart: after a hang-up the kernel takes the terminal away from the
// session, so the controlling terminal the bridge had at start no longer opens.
namespace glovebridge::bridge {

class TerminalWatch {
 public:
  TerminalWatch();  // notes whether the bridge has a controlling terminal now
  // It had one at start, and it is gone.
  bool hung_up() const;

 private:
  bool had_terminal_ = false;
};

}  // namespace glovebridge::bridge
