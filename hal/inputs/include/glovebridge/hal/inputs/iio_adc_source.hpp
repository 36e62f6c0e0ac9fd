#pragma once
// Home-made flex sensors on an ADC the kernel drives through IIO (an MCP3008 or
// ADS1115 on SPI/I2C, the BeagleBone's on-chip ADC). Each finger is one channel:
// <device>/in_voltageK_raw, read with pread() on a kept-open fd at `rate_hz`;
// in_voltageK_scale (or the shared in_voltage_scale) is read once for the log.
// Readings are scaled from `bits` to 12 bits and, if a FlexRange is given,
// stretched so open hand -> 0 and fist -> 4095.
#include <array>
#include <optional>
#include <string>

#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/glove_source.hpp"
#include "glovebridge/hal/inputs/flex_range.hpp"

namespace glovebridge::hal::inputs {

struct IioAdcOptions {
  // One of: a device folder path, "iio:deviceN", or empty with `name` set.
  std::string device;
  std::string name;  // match <sysfs>/bus/iio/devices/*/name (device numbers are not stable)
  std::string sysfs_root = "/sys";
  std::array<int, kFingers> channel{0, 1, 2, 3, 4};
  int bits = 12;
  double rate_hz = 100.0;
  std::optional<FlexRange> range;
  int retry_ms = 500;
};

// Resolves options to a device folder; "" with `why` set when none matches.
std::string resolve_iio_device(const IioAdcOptions& options, std::string& why);

// Parses a sysfs integer ("512\n", "  -3"); false on anything else.
bool parse_sysfs_int(const char* text, std::size_t len, long& out);

class IioAdcSource final : public GloveSource {
 public:
  IioAdcSource(IioAdcOptions options, const Clock* clock = nullptr);
  ~IioAdcSource() override;
  IioAdcSource(const IioAdcSource&) = delete;
  IioAdcSource& operator=(const IioAdcSource&) = delete;

  ReadResult read(RawFrame& out, int timeout_ms) override;
  SourceStats stats() const override { return stats_; }
  std::string describe() const override;
  // Volts per count per finger, from the _scale files (mV/count / 1000); 0 if absent.
  const std::array<double, kFingers>& volts_per_count() const { return volts_; }
  const std::string& last_error() const { return last_error_; }
  std::string why_no_glove() const override { return last_error_; }

 private:
  bool open_all();
  void close_all();

  IioAdcOptions opt_;
  MonotonicClock own_clock_;
  const Clock* clock_;
  std::string dir_;
  std::array<int, kFingers> fd_{-1, -1, -1, -1, -1};
  std::array<double, kFingers> volts_{};
  std::uint64_t period_us_;
  std::uint64_t next_sample_us_ = 0;
  std::uint64_t next_retry_us_ = 0;
  bool delivered_ = false;
  SourceStats stats_;
  std::string last_error_;
};

}  // namespace glovebridge::hal::inputs
