#pragma once
// The live view for a terminal (the board's `sink json` when stdout is one):
// live_view_layout.hpp lays it out for the terminal's size, this sink puts it
// on the screen. Redrawn in place at most every 50 ms of glove time (poses in
// between are counted as dropped: the view is for eyes, not for data), and at
// once when the terminal is resized (SIGWINCH).
//
// A terminal that can move the cursor (terminal.hpp) gets the alternate
// screen, and each frame is written line by line at its row, each line cleared
// to its end and the screen below the view cleared, so nothing of an earlier
// frame (or of a message on stderr) stays. One that cannot (TERM=dumb, not a
// terminal) gets the compact line, rewritten after a carriage return.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/outputs/live_view_layout.hpp"
#include "glovebridge/hal/outputs/terminal.hpp"
#include "glovebridge/hal/pose_sink.hpp"

namespace glovebridge::hal::outputs {

class LiveView final : public hal::PoseSink {
 public:
  // `out` is the terminal; `hands` the hands the board has gloves for.
  LiveView(std::FILE* out, std::vector<std::string> motion_names, std::string title,
           core::HandMask hands = core::kRightHand);
  ~LiveView() override;
  void publish(const hal::Pose& pose) override;
  void poll() override;  // redraws after a resize, with or without a new pose
  hal::SinkStats stats() const override { return stats_; }
  bool closed() const override { return closed_; }
  std::string describe() const override { return "live view on the terminal"; }
  // The web view's address, shown in the header while it is on.
  void set_web_url(std::string url) { content_.web_url = std::move(url); }
  void show_view_url(const std::string& url) override { set_web_url(url); }

 private:
  void draw();
  std::string full_screen_frame(const LiveViewFrame& frame, bool clear);
  std::string carriage_return_line(const LiveViewFrame& frame);

  std::FILE* out_;
  int fd_;  // out_'s descriptor: frames are written to it directly
  Terminal term_;
  ResizeWatch resize_;
  LiveViewContent content_;
  TerminalSize size_;
  std::uint32_t resizes_seen_ = 0;
  bool entered_ = false;           // the alternate screen is up
  std::size_t compact_width_ = 0;  // the last carriage-return line's length
  std::uint64_t last_draw_us_ = 0;
  bool drawn_ = false;
  hal::SinkStats stats_;
  bool closed_ = false;
};

}  // namespace glovebridge::hal::outputs
