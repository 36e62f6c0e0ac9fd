#include "glovebridge/hal/inputs/usb_glove_source.hpp"

#include <poll.h>

#include <algorithm>
#include <cstdio>
#include <span>

#include "glovebridge/hal/inputs/fivedt_usb.hpp"

namespace glovebridge::hal::inputs {

UsbGloveSource::UsbGloveSource(std::unique_ptr<UsbReportLink> link, UsbSourceOptions options,
                               const Clock* clock)
    : link_(std::move(link)), opt_(options), clock_(clock ? clock : &own_clock_) {}

ReadResult UsbGloveSource::read(RawFrame& out, int timeout_ms) {
  timeout_ms = std::max(timeout_ms, 0);
  const std::uint64_t start = clock_->now_us();
  const std::uint64_t deadline = start + static_cast<std::uint64_t>(timeout_ms) * 1000u;

  if (!link_->is_open()) {
    std::uint64_t now = start;
    if (now >= next_retry_us_) {
      next_retry_us_ = now + static_cast<std::uint64_t>(opt_.retry_ms) * 1000u;
      if (link_->open(last_error_)) {
        last_error_.clear();
        last_report_us_ = now;  // the silence clock starts at the connection
        reported_ = false;
      }
    }
    if (!link_->is_open()) {
      // Wait out this call's time (capped at the next retry) without spinning.
      std::uint64_t until = std::min(deadline, next_retry_us_);
      if (until > now) ::poll(nullptr, 0, static_cast<int>((until - now + 999) / 1000));
      return ReadResult::timeout;
    }
  }

  // Big enough that an over-long report shows up as over-long, not truncated.
  std::uint8_t buf[256];
  for (;;) {
    const std::uint64_t now = clock_->now_us();
    const int remaining = now >= deadline ? 0 : static_cast<int>((deadline - now) / 1000);
    std::size_t len = 0;
    auto st = link_->read_report(buf, sizeof buf, len, remaining);
    const std::uint64_t t = clock_->now_us();
    if (st == UsbReportLink::Status::report) {
      if (len != kUsbReportSize) {
        ++stats_.malformed;
        last_report_us_ = t;  // the glove is alive, just talking nonsense
        reported_ = true;
        if (t >= deadline) return ReadResult::timeout;
        continue;
      }
      if (decode_usb_report(std::span<const std::uint8_t>(buf, len), out) == ReportStatus::clamped)
        ++clamped_;
      if (opt_.left_little_first) {
        const auto pid = link_->open_product();
        if (pid && product_hand(*pid) == core::Hand::left)
          std::reverse(out.counts.begin(), out.counts.end());
      }
      out.t_us = t;
      last_report_us_ = t;
      reported_ = true;
      ++stats_.frames;
      return ReadResult::frame;
    }
    const bool silent = t - last_report_us_ >= static_cast<std::uint64_t>(opt_.silence_ms) * 1000u;
    if (st == UsbReportLink::Status::gone || silent) {
      last_error_ = st == UsbReportLink::Status::gone
                        ? "device gone"
                        : "no report for " + std::to_string(opt_.silence_ms) + " ms";
      link_->close();
      next_retry_us_ = t + static_cast<std::uint64_t>(opt_.retry_ms) * 1000u;
      // A node that opened but never sent a report was not a working glove:
      // keep looking without calling it a loss.
      if (!reported_) return ReadResult::timeout;
      ++stats_.losses;
      return ReadResult::lost;
    }
    return ReadResult::timeout;
  }
}

std::string UsbGloveSource::notice() const {
  const auto pid = link_->is_open() ? link_->open_product() : std::nullopt;
  if (!pid || product_hand(*pid) == opt_.hand) return {};
  const char* glove = core::hand_name(product_hand(*pid));
  char id[8];
  std::snprintf(id, sizeof id, "0x%04x", *pid);
  return std::string("the glove is a ") + glove + "-hand one (product id " + id +
         ") but this source is the " + core::hand_name(opt_.hand) +
         " hand's: its poses go out as the " + core::hand_name(opt_.hand) +
         " hand's (say hand=" + glove + " on the source line)";
}

std::string UsbGloveSource::describe() const { return "5DT USB glove via " + link_->describe(); }

}  // namespace glovebridge::hal::inputs
