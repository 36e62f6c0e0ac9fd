#pragma once
// Plays a USB report recording (usb_report_file.hpp) through the live decoder:
// reports that are not 64 bytes are dropped and counted as they would be live,
// and a gap of `silence_ms` or more between two reports is reported as one loss
// before the report after it, as the live source would have seen it.
#include <vector>

#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/glove_source.hpp"
#include "glovebridge/hal/inputs/usb_report_file.hpp"

namespace glovebridge::hal::inputs {

struct ReplayOptions {
  bool realtime = true;  // wait out the recorded gaps (false: as fast as read() is called)
  bool loop = false;
  int silence_ms = 2000;
};

class UsbReplaySource final : public GloveSource {
 public:
  UsbReplaySource(std::vector<RecordedReport> reports, std::string name, ReplayOptions options = {},
                  const Clock* clock = nullptr);

  ReadResult read(RawFrame& out, int timeout_ms) override;
  SourceStats stats() const override { return stats_; }
  std::string describe() const override;

 private:
  std::vector<RecordedReport> reports_;
  std::string name_;
  ReplayOptions opt_;
  MonotonicClock own_clock_;
  const Clock* clock_;
  std::size_t pos_ = 0;
  bool started_ = false;
  bool loss_reported_ = false;
  std::uint64_t base_us_ = 0;    // clock time of the first report
  std::uint64_t offset_us_ = 0;  // recorded time added by earlier loops
  SourceStats stats_;
};

}  // namespace glovebridge::hal::inputs
