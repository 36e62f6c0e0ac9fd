#pragma once
// A sysfs-shaped folder for an IIO ADC: <root>/bus/iio/devices/iio:deviceN/
// with name, in_voltageK_raw and in_voltage_scale, as the kernel lays them out.
// Values are rewritten in place (fixed width, space padded) so a reader holding
// the file open and using pread() - as the real source does - sees each update
// and never a half-written value. remove() unlinks the device like an unbind.
#include <cstdint>
#include <string>
#include <vector>

namespace glovebridge::sim {

class FakeIioDevice {
 public:
  FakeIioDevice(std::string sysfs_root, int index, std::string name, int channels,
                double scale_mv = 0.805664062);
  ~FakeIioDevice();
  FakeIioDevice(const FakeIioDevice&) = delete;
  FakeIioDevice& operator=(const FakeIioDevice&) = delete;

  std::string dir() const { return dir_; }
  void set(int channel, long value);
  // Writes arbitrary text into a channel file (malformed-value tests).
  void set_text(int channel, const std::string& text);
  void remove();

 private:
  std::string dir_;
  std::vector<int> fds_;
};

}  // namespace glovebridge::sim
