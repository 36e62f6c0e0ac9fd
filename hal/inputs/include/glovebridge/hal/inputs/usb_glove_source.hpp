#pragma once
// The 5DT USB glove as a GloveSource, over either report link. It owns the rules
// both backends share: a report that is not 64 bytes is dropped and counted; a
// glove that sends nothing for `silence_ms` (2 s) or whose link reports "gone" is
// lost once, closed, and looked for again every `retry_ms` until it is back.
// A node that opens but never reports is closed and retried without a loss.
#include <memory>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/glove_source.hpp"
#include "glovebridge/hal/inputs/usb_link.hpp"

namespace glovebridge::hal::inputs {

struct UsbSourceOptions {
  int silence_ms = 2000;
  int retry_ms = 500;
  // A left glove (product id bit 0) whose words run little finger first: the
  // board's left_order=little-first. VRPN's driver reads both hands' words
  // alike, so the default is thumb first.
  bool left_little_first = false;
  // The board's hand for this glove (hand=, right when not said): a glove whose
  // product id says the other hand is told once on stderr (notice()).
  core::Hand hand = core::Hand::right;
};

class UsbGloveSource final : public GloveSource {
 public:
  // `clock` must outlive the source; nullptr uses a private monotonic clock.
  UsbGloveSource(std::unique_ptr<UsbReportLink> link, UsbSourceOptions options = {},
                 const Clock* clock = nullptr);

  ReadResult read(RawFrame& out, int timeout_ms) override;
  SourceStats stats() const override { return stats_; }
  std::string describe() const override;
  // Why the last connection attempt failed ("" when connected), for logs.
  const std::string& last_error() const { return last_error_; }
  std::string why_no_glove() const override { return last_error_; }
  std::string notice() const override;
  std::uint64_t clamped_reports() const { return clamped_; }

 private:
  std::unique_ptr<UsbReportLink> link_;
  UsbSourceOptions opt_;
  MonotonicClock own_clock_;
  const Clock* clock_;
  SourceStats stats_;
  std::uint64_t clamped_ = 0;
  std::uint64_t last_report_us_ = 0;
  std::uint64_t next_retry_us_ = 0;
  bool reported_ = false;  // a report came since the link was opened
  std::string last_error_;
};

}  // namespace glovebridge::hal::inputs
