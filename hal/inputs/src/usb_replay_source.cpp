#include "glovebridge/hal/inputs/usb_replay_source.hpp"

#include <poll.h>

#include <algorithm>
#include <span>

#include "glovebridge/hal/inputs/fivedt_usb.hpp"

namespace glovebridge::hal::inputs {

UsbReplaySource::UsbReplaySource(std::vector<RecordedReport> reports, std::string name,
                                 ReplayOptions options, const Clock* clock)
    : reports_(std::move(reports)),
      name_(std::move(name)),
      opt_(options),
      clock_(clock ? clock : &own_clock_) {}

ReadResult UsbReplaySource::read(RawFrame& out, int timeout_ms) {
  const std::uint64_t start = clock_->now_us();
  const std::uint64_t deadline =
      start + static_cast<std::uint64_t>(std::max(timeout_ms, 0)) * 1000u;
  if (!started_) {
    started_ = true;
    base_us_ = start;
  }
  for (;;) {
    if (pos_ >= reports_.size()) {
      if (!opt_.loop || reports_.empty()) return ReadResult::ended;
      offset_us_ += reports_.back().t_us - reports_.front().t_us + 1;
      pos_ = 0;
    }
    const RecordedReport& r = reports_[pos_];
    const std::uint64_t rec = r.t_us - reports_.front().t_us + offset_us_;
    if (pos_ > 0 && !loss_reported_ &&
        r.t_us - reports_[pos_ - 1].t_us >= static_cast<std::uint64_t>(opt_.silence_ms) * 1000u) {
      loss_reported_ = true;
      ++stats_.losses;
      return ReadResult::lost;
    }
    std::uint64_t t = base_us_ + rec;
    if (opt_.realtime) {
      const std::uint64_t now = clock_->now_us();
      if (t > now) {
        if (t > deadline) {
          if (deadline > now) ::poll(nullptr, 0, static_cast<int>((deadline - now + 999) / 1000));
          return ReadResult::timeout;
        }
        ::poll(nullptr, 0, static_cast<int>((t - now + 999) / 1000));
      }
    } else {
      t = r.t_us + offset_us_;  // keep the recorded times
    }
    ++pos_;
    loss_reported_ = false;
    if (decode_usb_report(std::span<const std::uint8_t>(r.bytes), out) ==
        ReportStatus::bad_length) {
      ++stats_.malformed;
      continue;
    }
    out.t_us = t;
    ++stats_.frames;
    return ReadResult::frame;
  }
}

std::string UsbReplaySource::describe() const {
  return "5DT USB report replay " + name_ + " (" + std::to_string(reports_.size()) + " reports" +
         (opt_.realtime ? ", real time" : "") + (opt_.loop ? ", looping" : "") + ")";
}

}  // namespace glovebridge::hal::inputs
