#include "glovebridge/hal/outputs/hid_sink.hpp"

#include <cerrno>

namespace glovebridge::hal::outputs {

HidSink::HidSink(std::unique_ptr<ReportPort> port, const Clock& clock,
                 std::uint64_t reopen_interval_us, bool send_curl_report)
    : port_(std::move(port)),
      clock_(clock),
      reopen_interval_us_(reopen_interval_us),
      send_curl_(send_curl_report) {
  if (port_->open() != 0) {
    state_ = HidLinkState::port_gone;
    last_reopen_us_ = clock_.now_us();
    reopen_tried_ = true;
  }
}

void HidSink::publish(const Pose& pose) {
  Slot& s = slot_[static_cast<int>(pose.hand)];
  if (s.pose_pending) {
    ++stats_.dropped;  // the older pose never got its main report out
  } else if (s.count > 0) {
    ++counters_.curl_replaced;
  }
  s.pose = hid::encode_pose_report(pose);
  s.curl = hid::encode_curl_report(pose);
  s.pose_pending = true;
  s.count = send_curl_ ? 2 : 1;
  flush();
}

void HidSink::poll() {
  if (state_ == HidLinkState::port_gone) try_reopen();
  if (pending()) flush();
}

void HidSink::try_reopen() {
  const std::uint64_t now = clock_.now_us();
  if (reopen_tried_ && now - last_reopen_us_ < reopen_interval_us_) return;
  reopen_tried_ = true;
  last_reopen_us_ = now;
  if (port_->open() == 0) {
    state_ = HidLinkState::streaming;
    ++counters_.reopens;
  }
}

void HidSink::flush() {
  if (state_ == HidLinkState::port_gone) {
    try_reopen();
    if (state_ == HidLinkState::port_gone) return;
  }
  for (int k = 0; k < core::kMaxHands; ++k) {
    Slot& s = slot_[next_hand_];
    const int before = s.count;
    if (before > 0 && !flush_slot(s)) {
      // The node is full. A hand that got a report out passes the turn on, so
      // a hand that publishes faster than the node drains cannot starve the
      // other; one that got nothing out keeps it.
      if (s.count != before) next_hand_ = (next_hand_ + 1) % core::kMaxHands;
      return;
    }
    next_hand_ = (next_hand_ + 1) % core::kMaxHands;
  }
}

bool HidSink::flush_slot(Slot& s) {
  while (s.count > 0) {
    const bool is_pose = s.pose_pending;
    const int rc = is_pose ? port_->write_report(s.pose) : port_->write_report(s.curl);
    if (rc == 0) {
      state_ = HidLinkState::streaming;
      --s.count;
      if (is_pose) {
        s.pose_pending = false;
        ++stats_.sent;
      }
      continue;
    }
    if (rc == EAGAIN) {
      ++counters_.busy;  // the previous report is still in flight: try again later
      return false;
    }
    if (rc == ESHUTDOWN) {
      if (state_ != HidLinkState::waiting_for_host) ++counters_.host_waits;
      state_ = HidLinkState::waiting_for_host;  // quiet: not an error
      return false;
    }
    ++stats_.errors;
    if (rc == ENODEV || rc == ENOENT || rc == EBADF || rc == ENXIO || rc == ECONNREFUSED ||
        rc == ENOTCONN) {
      state_ = HidLinkState::port_gone;
      last_reopen_us_ = clock_.now_us();
      reopen_tried_ = true;
      return false;  // keep the newest pose for when the port is back
    }
    // Any other error loses this pose (counted as an error, not a drop).
    s.count = 0;
    s.pose_pending = false;
    return true;
  }
  return true;
}

std::string HidSink::describe() const {
  const char* s = state_ == HidLinkState::streaming          ? "streaming"
                  : state_ == HidLinkState::waiting_for_host ? "waiting for host"
                                                             : "port gone";
  return "hid -> " + port_->describe() + " (" + s + ")";
}

}  // namespace glovebridge::hal::outputs
