#pragma once
// Simulated 5DT USB input: the emulator's own encoder for 64-byte reports (not
// the decoder's code, so a decoder bug cannot cancel out), a generator of
// report recordings with optional bad reports and gaps, and a fake sysfs + /dev
// tree whose hidraw "node" is a FIFO the test writes reports into, so the real
// hidraw lookup and read path run.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "glovebridge/hal/inputs/usb_report_file.hpp"

namespace glovebridge::sim {

// Thumb..little in words 0, 3, 6, 9, 12 (big-endian); the words between them
// hold the 14-sensor glove's other sensors, here a fixed filler.
std::vector<std::uint8_t> make_usb_report(const std::array<std::uint16_t, 5>& counts);

// Smooth open/close motion for five fingers: each finger a raised cosine
// between `lo` and `hi` counts with its own phase, period `period_s`.
std::array<std::uint16_t, 5> synthetic_counts(double t_s, double period_s = 2.0, int lo = 600,
                                              int hi = 3400);

struct ReportGenOptions {
  int count = 150;
  double rate_hz = 75.0;
  int bad_every = 0;  // every Nth report is 63 bytes long (0 = none)
  int gap_at = -1;    // insert a silence of gap_ms before report number gap_at
  int gap_ms = 2500;
};
std::vector<hal::inputs::RecordedReport> generate_reports(const ReportGenOptions& options);
void write_report_file(const std::string& path,
                       const std::vector<hal::inputs::RecordedReport>& reports);

// root/sys/class/hidraw/<name>/device/uevent and root/dev/<name> (a FIFO).
class FakeHidrawTree {
 public:
  explicit FakeHidrawTree(std::string root);
  ~FakeHidrawTree();
  FakeHidrawTree(const FakeHidrawTree&) = delete;
  FakeHidrawTree& operator=(const FakeHidrawTree&) = delete;

  std::string sysfs_root() const { return root_ + "/sys"; }
  std::string dev_root() const { return root_ + "/dev"; }

  // Adds a device (sysfs entry + FIFO, held open for writing).
  void plug(const std::string& name, std::uint16_t vendor, std::uint16_t product,
            const std::string& hid_name = "5DT Data Glove 5 Ultra");
  // Adds only a sysfs entry with a raw uevent text (malformed-id tests).
  void add_uevent(const std::string& name, const std::string& uevent_text);
  // Writes one report to the device's FIFO. The reader sees it as one read()
  // only if it reads before the next write: tests alternate send and read.
  void send(const std::string& name, const std::vector<std::uint8_t>& report);
  // Closes the FIFO (the reader sees end of file) and removes both entries.
  void unplug(const std::string& name);

 private:
  struct Dev {
    std::string name;
    int fd = -1;
  };
  std::string root_;
  std::vector<Dev> devs_;
};

}  // namespace glovebridge::sim
