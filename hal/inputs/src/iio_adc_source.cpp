#include "glovebridge/hal/inputs/iio_adc_source.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "glovebridge/hal/inputs/scale.hpp"

namespace glovebridge::hal::inputs {
namespace fs = std::filesystem;

namespace {

std::string read_line(const fs::path& p) {
  std::ifstream f(p);
  std::string s;
  if (f) std::getline(f, s);
  return s;
}

}  // namespace

bool parse_sysfs_int(const char* text, std::size_t len, long& out) {
  std::string s(text, len);
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t\n");
  if (b == std::string::npos || e == std::string::npos) return false;
  s = s.substr(b, e - b + 1);
  errno = 0;
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno != 0) return false;
  out = v;
  return true;
}

std::string resolve_iio_device(const IioAdcOptions& o, std::string& why) {
  const fs::path base = fs::path(o.sysfs_root) / "bus" / "iio" / "devices";
  if (!o.device.empty()) {
    fs::path p = o.device.find('/') != std::string::npos ? fs::path(o.device) : base / o.device;
    std::error_code ec;
    if (fs::is_directory(p, ec)) return p.string();
    why = p.string() + ": no such IIO device folder";
    return "";
  }
  std::error_code ec;
  fs::directory_iterator it(base, ec);
  if (ec) {
    why = base.string() + ": " + ec.message();
    return "";
  }
  std::vector<std::string> hits;
  for (const auto& d : it)
    if (read_line(d.path() / "name") == o.name) hits.push_back(d.path().string());
  std::sort(hits.begin(), hits.end());
  if (hits.empty()) {
    why = "no IIO device named '" + o.name + "' under " + base.string();
    return "";
  }
  return hits.front();
}

IioAdcSource::IioAdcSource(IioAdcOptions options, const Clock* clock)
    : opt_(std::move(options)), clock_(clock ? clock : &own_clock_) {
  if (opt_.bits < 1 || opt_.bits > 24) throw std::invalid_argument("bits must be 1..24");
  if (!(opt_.rate_hz > 0 && opt_.rate_hz <= 10000))
    throw std::invalid_argument("rate_hz must be in (0, 10000]");
  if (opt_.range)
    if (auto why = validate(*opt_.range); !why.empty())
      throw std::invalid_argument("range: " + why);
  period_us_ = static_cast<std::uint64_t>(std::llround(1e6 / opt_.rate_hz));
}

IioAdcSource::~IioAdcSource() { close_all(); }

void IioAdcSource::close_all() {
  for (int& fd : fd_) {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
}

bool IioAdcSource::open_all() {
  dir_ = resolve_iio_device(opt_, last_error_);
  if (dir_.empty()) return false;
  for (int f = 0; f < kFingers; ++f) {
    const auto i = static_cast<std::size_t>(f);
    const std::string k = std::to_string(opt_.channel[i]);
    const fs::path raw = fs::path(dir_) / ("in_voltage" + k + "_raw");
    fd_[i] = ::open(raw.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_[i] < 0) {
      last_error_ = raw.string() + ": " + std::strerror(errno);
      close_all();
      return false;
    }
    std::string sc = read_line(fs::path(dir_) / ("in_voltage" + k + "_scale"));
    if (sc.empty()) sc = read_line(fs::path(dir_) / "in_voltage_scale");
    volts_[i] = sc.empty() ? 0.0 : std::atof(sc.c_str()) / 1000.0;  // IIO scale is mV/count
  }
  last_error_.clear();
  return true;
}

ReadResult IioAdcSource::read(RawFrame& out, int timeout_ms) {
  const std::uint64_t now = clock_->now_us();
  const std::uint64_t deadline = now + static_cast<std::uint64_t>(std::max(timeout_ms, 0)) * 1000u;
  if (fd_[0] < 0) {
    if (now >= next_retry_us_) {
      next_retry_us_ = now + static_cast<std::uint64_t>(opt_.retry_ms) * 1000u;
      if (open_all()) {
        delivered_ = false;
        next_sample_us_ = now;
      }
    }
    if (fd_[0] < 0) {
      const std::uint64_t until = std::min(deadline, next_retry_us_);
      if (until > now) ::poll(nullptr, 0, static_cast<int>((until - now + 999) / 1000));
      return ReadResult::timeout;
    }
  }
  // Sample on a fixed grid so the rate does not drift with read latency.
  if (next_sample_us_ > now) {
    if (next_sample_us_ > deadline) {
      if (deadline > now) ::poll(nullptr, 0, static_cast<int>((deadline - now + 999) / 1000));
      return ReadResult::timeout;
    }
    ::poll(nullptr, 0, static_cast<int>((next_sample_us_ - now + 999) / 1000));
  }
  const std::uint64_t t = clock_->now_us();
  next_sample_us_ += period_us_;
  if (next_sample_us_ + period_us_ < t)
    next_sample_us_ = t + period_us_;  // fell behind: skip ahead

  bool malformed = false;
  for (std::size_t i = 0; i < fd_.size(); ++i) {
    char text[32];
    ssize_t n = ::pread(fd_[i], text, sizeof text - 1, 0);
    // A removed sysfs device answers ENODEV; a file we hold that was unlinked
    // (a simulated tree torn down) is gone just the same.
    struct stat st {};
    if (n >= 0 && ::fstat(fd_[i], &st) == 0 && st.st_nlink == 0) {
      n = -1;
      errno = ENODEV;
    }
    if (n < 0) {
      // ENODEV and friends: the driver was unbound or the device unplugged.
      last_error_ =
          dir_ + " channel " + std::to_string(opt_.channel[i]) + ": " + std::strerror(errno);
      close_all();
      next_retry_us_ = t + static_cast<std::uint64_t>(opt_.retry_ms) * 1000u;
      if (delivered_) {
        ++stats_.losses;
        return ReadResult::lost;
      }
      return ReadResult::timeout;
    }
    long v = 0;
    if (!parse_sysfs_int(text, static_cast<std::size_t>(n), v)) {
      malformed = true;
      continue;
    }
    out.counts[i] = scale_to_12bit(v, opt_.bits);
  }
  if (malformed) {
    ++stats_.malformed;
    return ReadResult::timeout;
  }
  if (opt_.range) apply_range(*opt_.range, out.counts);
  out.t_us = t;
  delivered_ = true;
  ++stats_.frames;
  return ReadResult::frame;
}

std::string IioAdcSource::describe() const {
  std::string s = "IIO ADC " +
                  (dir_.empty() ? (opt_.device.empty() ? "name=" + opt_.name : opt_.device) : dir_);
  s += " channels";
  for (int c : opt_.channel) s += " " + std::to_string(c);
  s += ", " + std::to_string(opt_.bits) + "-bit at " +
       std::to_string(static_cast<int>(opt_.rate_hz)) + " Hz";
  if (opt_.range) s += ", open/fist range applied";
  return s;
}

}  // namespace glovebridge::hal::inputs
