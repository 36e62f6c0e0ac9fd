#include "glovebridge/hal/outputs/can_sink.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace glovebridge::hal::outputs {

CanSink::CanSink(std::unique_ptr<CanPort> port, can::Layout layout, const Clock& clock,
                 std::uint64_t reopen_interval_us)
    : port_(std::move(port)),
      layout_(layout),
      clock_(clock),
      reopen_interval_us_(reopen_interval_us) {
  can::check_layout(layout_);
  if (const int rc = port_->open(); rc != 0) mark_gone(rc);
}

void CanSink::mark_gone(int err) {
  if (state_ != CanLinkState::gone) ++counters_.gone;
  state_ = CanLinkState::gone;
  counters_.last_error = err;
  gone_since_us_ = clock_.now_us();
}

bool CanSink::reopen_due() {
  if (clock_.now_us() - gone_since_us_ < reopen_interval_us_) return false;
  gone_since_us_ = clock_.now_us();
  if (const int rc = port_->open(); rc != 0) {
    counters_.last_error = rc;
    return false;
  }
  ++counters_.reopens;
  state_ = CanLinkState::up;
  return true;
}

void CanSink::publish(const Pose& pose) {
  Slot& s = slot_[static_cast<int>(pose.hand)];
  if (s.pending.count - s.next > 0) ++stats_.dropped;
  s.pending = can::encode_pose(pose, layout_);
  s.next = 0;
  flush();
}

void CanSink::poll() {
  if (pending_frames() > 0 || state_ == CanLinkState::gone) flush();
}

void CanSink::flush() {
  if (state_ == CanLinkState::gone && !reopen_due()) return;
  for (int k = 0; k < core::kMaxHands; ++k) {
    Slot& s = slot_[next_hand_];
    const int before = s.next;
    if (s.next < s.pending.count && !flush_slot(s)) {
      // The queue is full. A hand that got a frame out passes the turn on, so
      // a hand that publishes faster than the bus drains cannot starve the
      // other; one that got nothing out keeps it.
      if (s.next != before) next_hand_ = (next_hand_ + 1) % core::kMaxHands;
      return;
    }
    next_hand_ = (next_hand_ + 1) % core::kMaxHands;
  }
}

bool CanSink::flush_slot(Slot& s) {
  while (s.next < s.pending.count) {
    const int rc = port_->send(s.pending.frames[static_cast<std::size_t>(s.next)]);
    if (rc == 0) {
      state_ = CanLinkState::up;
      ++counters_.frames;
      if (++s.next == s.pending.count) ++stats_.sent;
      continue;
    }
    counters_.last_error = rc;
    if (rc == ENOBUFS || rc == EAGAIN) {
      ++counters_.queue_full;
      return false;
    }
    if (rc == ENETDOWN) {
      if (state_ != CanLinkState::down) ++counters_.link_down;
      state_ = CanLinkState::down;
      return false;
    }
    if (rc == ENODEV || rc == ENXIO || rc == EBADF) {
      ++stats_.errors;
      mark_gone(rc);
      return false;
    }
    ++stats_.errors;
    s.next = s.pending.count;  // lose this pose: retrying would fail the same way
    return true;
  }
  return true;
}

std::string CanSink::describe() const {
  std::string s = "can -> " + port_->describe();
  char base[64];
  std::snprintf(base, sizeof base, " base 0x%X (left 0x%X)%s%s", layout_.base_id,
                layout_.left_base_id, layout_.extended ? " extended" : "", layout_.fd ? " fd" : "");
  s += base;
  switch (state_) {
    case CanLinkState::up:
      return s + " (up)";
    case CanLinkState::down:
      return s + " (link down)";
    case CanLinkState::gone:
      return s + " (unavailable: " + std::strerror(counters_.last_error) + ")";
  }
  return s;
}

}  // namespace glovebridge::hal::outputs
