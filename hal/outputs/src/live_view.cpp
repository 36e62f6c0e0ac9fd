#include "glovebridge/hal/outputs/live_view.hpp"

#include <unistd.h>

#include <cerrno>

#include "glovebridge/hal/outputs/json_sink.hpp"

namespace glovebridge::hal::outputs {

LiveView::LiveView(std::FILE* out, std::vector<std::string> motion_names, std::string title,
                   core::HandMask hands)
    : out_(out), fd_(::fileno(out)), term_(fd_) {
  std::fflush(out_);  // anything already buffered goes first
  content_.title = std::move(title);
  content_.motions = std::move(motion_names);
  for (const core::Hand h : {core::Hand::right, core::Hand::left})
    if (hands & core::hand_bit(h)) content_.hands.push_back(h);
  if (content_.hands.empty()) content_.hands.push_back(core::Hand::right);
  size_ = term_.size();
  resizes_seen_ = resize_.resizes();
}

LiveView::~LiveView() {
  if (closed_ || !drawn_) return;
  // Back to the shell's screen, with the last state on one line.
  std::string out = entered_ ? term_.leave() : std::string("\n");
  if (entered_) out += compact_live_line(content_, size_.columns) + "\n";
  std::fputs(out.c_str(), out_);
  std::fflush(out_);
}

void LiveView::publish(const hal::Pose& pose) {
  if (closed_) {
    ++stats_.dropped;
    return;
  }
  // A pose of a hand the board did not name still shows (a board's `hand`
  // may differ from what a recording says).
  bool known = false;
  for (const core::Hand h : content_.hands) known = known || h == pose.hand;
  if (!known) content_.hands.push_back(pose.hand);
  content_.last[static_cast<std::size_t>(pose.hand)] = pose;
  // Draw at most every 50 ms of glove time, and at once after a resize.
  const bool resized = resize_.resizes() != resizes_seen_;
  if (drawn_ && !resized && pose.t_us < last_draw_us_ + 50000 && pose.t_us >= last_draw_us_) {
    ++stats_.dropped;
    return;
  }
  last_draw_us_ = pose.t_us;
  draw();
}

void LiveView::poll() {
  if (!closed_ && drawn_ && resize_.resizes() != resizes_seen_) draw();
}

std::string LiveView::full_screen_frame(const LiveViewFrame& frame, bool clear) {
  std::string out;
  if (!entered_) {
    out += term_.enter();
    entered_ = true;
    clear = true;
  }
  if (clear) out += term_.clear_screen();
  const auto columns = static_cast<std::size_t>(size_.columns);
  int row = 0;
  for (const std::string& line : frame.lines) {
    out += term_.move_to(row++, 0);
    out += line;
    // A line of the full width leaves the cursor past the last column, where
    // an erase would take the last character with it; it has nothing to clear.
    if (line.size() < columns) out += term_.clear_to_line_end();
  }
  if (row < size_.rows) {
    out += term_.move_to(row, 0);
    if (!term_.clear_to_screen_end().empty()) {
      out += term_.clear_to_screen_end();
    } else {
      for (int r = row; r < size_.rows; ++r) out += term_.move_to(r, 0) + term_.clear_to_line_end();
      out += term_.move_to(row, 0);
    }
  }
  return out;
}

std::string LiveView::carriage_return_line(const LiveViewFrame& frame) {
  // One column short of the width: a terminal that wraps at the last column
  // (no "xenl") would otherwise start a new line.
  std::string line = frame.lines.empty() ? std::string() : frame.lines.front();
  const auto width = static_cast<std::size_t>(size_.columns > 1 ? size_.columns - 1 : 1);
  if (line.size() > width) line.resize(width);
  const std::size_t shown = line.size();
  if (shown < compact_width_) line.append(compact_width_ - shown, ' ');  // over the last one
  compact_width_ = shown;
  return "\r" + line;
}

void LiveView::draw() {
  const std::uint32_t resizes = resize_.resizes();
  const bool resized = resizes != resizes_seen_;
  resizes_seen_ = resizes;
  if (resized || !drawn_) size_ = term_.size();
  const LiveViewFrame frame =
      layout_live_view(content_, size_.columns, size_.rows, term_.can_address());
  const std::string out =
      term_.can_address() ? full_screen_frame(frame, resized) : carriage_return_line(frame);
  // The whole frame in one write(2), not through stdio (a terminal's stdout
  // is flushed every kilobyte or so): the terminal gets it in one piece, and
  // shows a half-drawn frame for as short a time as it can.
  if (const int err = write_whole(fd_, out.data(), out.size())) {
    ++stats_.errors;
    closed_ = output_gone(out_, err, "live view");
    return;
  }
  drawn_ = true;
  ++stats_.sent;
}

}  // namespace glovebridge::hal::outputs
