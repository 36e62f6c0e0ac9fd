#pragma once
// The HID pose sink: the /dev/hidgN write policy, independent of where the
// bytes go (a ReportPort).
//
// f_hid keeps one IN report in flight: a non-blocking write while the host has
// not yet collected the previous one fails with EAGAIN. So each pose becomes
// two reports (1: pose, 2: finger curls) that wait in a one-pose pending slot;
// a newer pose replaces whatever of the older one has not gone, and is counted.
// ESHUTDOWN means no host has enabled the function (cable out, host asleep,
// before enumeration): the sink waits quietly, keeps only the newest pose, and
// streams again as soon as a write succeeds. A node that vanishes (ENODEV,
// ENOENT) is reopened at most once per `reopen_interval_us`.
// Each hand has its own pending slot (a two-glove board's poses go to one
// node, told apart by report id), and the hands take turns at the node, so a
// slow host delays both alike and neither replaces the other's pose.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/outputs/hid_report.hpp"
#include "glovebridge/hal/outputs/report_port.hpp"
#include "glovebridge/hal/pose_sink.hpp"

namespace glovebridge::hal::outputs {

enum class HidLinkState { streaming, waiting_for_host, port_gone };

struct HidSinkCounters {
  std::uint64_t busy = 0;           // writes answered EAGAIN
  std::uint64_t host_waits = 0;     // times the link went to waiting_for_host
  std::uint64_t curl_replaced = 0;  // report-2 copies replaced before they went
  std::uint64_t reopens = 0;        // successful reopen after port_gone
};

class HidSink final : public PoseSink {
 public:
  HidSink(std::unique_ptr<ReportPort> port, const Clock& clock,
          std::uint64_t reopen_interval_us = 1'000'000, bool send_curl_report = true);

  void publish(const Pose& pose) override;
  void poll() override;
  SinkStats stats() const override { return stats_; }
  std::string describe() const override;

  HidLinkState state() const { return state_; }
  const HidSinkCounters& counters() const { return counters_; }
  bool pending() const { return slot_[0].count > 0 || slot_[1].count > 0; }

 private:
  // The unsent reports of a hand's newest pose, in order.
  struct Slot {
    hid::PoseReport pose{};
    hid::CurlReport curl{};
    int count = 0;  // 0, 1 (curl only, or pose only without curls) or 2
    bool pose_pending = false;
  };
  void flush();
  // Writes `s`'s reports; false when the node took none more (busy, gone).
  bool flush_slot(Slot& s);
  void try_reopen();

  std::unique_ptr<ReportPort> port_;
  const Clock& clock_;
  std::uint64_t reopen_interval_us_;
  bool send_curl_;

  Slot slot_[core::kMaxHands];
  int next_hand_ = 0;  // the hand whose slot goes first

  HidLinkState state_ = HidLinkState::streaming;
  std::uint64_t last_reopen_us_ = 0;
  bool reopen_tried_ = false;
  SinkStats stats_;
  HidSinkCounters counters_;
};

}  // namespace glovebridge::hal::outputs
