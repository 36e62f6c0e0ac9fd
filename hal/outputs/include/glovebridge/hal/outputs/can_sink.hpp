#pragma once
// The CAN pose sink: encodes each pose with the glovebridge layout and queues
// its frames on a CanPort without ever blocking.
//
// Drop policy (docs/CAN.md):
// - transmit queue full (ENOBUFS, EAGAIN): the frames not yet queued stay
//   pending and are retried on poll(); a newer pose replaces them (counted as
//   dropped). Frames of one pose go in order with the status frame last, so a
//   receiver never mistakes a partial pose for a whole one.
// - interface down (ENETDOWN): not an error; the newest pose waits, every
//   publish()/poll() tries again, and streaming resumes when the link is up.
// - interface gone (ENODEV, ENXIO) or not there at start: the socket is closed
//   and reopened at most once per `reopen_interval_us`, so `ip link del` /
//   `ip link add` or a USB-CAN adapter re-plug need no restart.
// - anything else (EINVAL, EMSGSIZE, ...) counts as an error and loses the pose.
#include <cstdint>
#include <memory>
#include <string>

#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/outputs/can_codec.hpp"
#include "glovebridge/hal/outputs/can_port.hpp"
#include "glovebridge/hal/pose_sink.hpp"

namespace glovebridge::hal::outputs {

enum class CanLinkState { up, down, gone };

struct CanSinkCounters {
  std::uint64_t frames = 0;      // frames queued
  std::uint64_t queue_full = 0;  // sends answered ENOBUFS/EAGAIN
  std::uint64_t link_down = 0;   // transitions to `down`
  std::uint64_t gone = 0;        // transitions to `gone`
  std::uint64_t reopens = 0;     // successful reopens
  int last_error = 0;            // errno of the last failure of any kind
};

class CanSink final : public PoseSink {
 public:
  CanSink(std::unique_ptr<CanPort> port, can::Layout layout, const Clock& clock,
          std::uint64_t reopen_interval_us = 1'000'000);

  void publish(const Pose& pose) override;
  void poll() override;
  SinkStats stats() const override { return stats_; }
  std::string describe() const override;

  CanLinkState state() const { return state_; }
  const CanSinkCounters& counters() const { return counters_; }
  int pending_frames() const {
    return slot_[0].pending.count - slot_[0].next + slot_[1].pending.count - slot_[1].next;
  }

 private:
  // One hand's newest pose and how much of it is queued. Each hand has its
  // own, so a two-glove board's hands never replace each other's poses; a
  // full queue is shared out in turns.
  struct Slot {
    can::FrameSet pending;
    int next = 0;  // index of the first frame of `pending` not yet queued
  };
  // Queues `s`'s frames; false when the port took no more.
  bool flush_slot(Slot& s);
  void flush();
  bool reopen_due();
  void mark_gone(int err);

  std::unique_ptr<CanPort> port_;
  can::Layout layout_;
  const Clock& clock_;
  std::uint64_t reopen_interval_us_;
  Slot slot_[core::kMaxHands];
  int next_hand_ = 0;  // the hand whose slot goes first
  CanLinkState state_ = CanLinkState::up;
  std::uint64_t gone_since_us_ = 0;
  SinkStats stats_;
  CanSinkCounters counters_;
};

}  // namespace glovebridge::hal::outputs
