#include "glovebridge/sim/iio_tree.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace glovebridge::sim {
namespace fs = std::filesystem;

FakeIioDevice::FakeIioDevice(std::string sysfs_root, int index, std::string name, int channels,
                             double scale_mv) {
  const fs::path dir =
      fs::path(sysfs_root) / "bus" / "iio" / "devices" / ("iio:device" + std::to_string(index));
  fs::create_directories(dir);
  dir_ = dir.string();
  std::ofstream(dir / "name") << name << "\n";
  char sc[32];
  std::snprintf(sc, sizeof sc, "%.9f\n", scale_mv);
  std::ofstream(dir / "in_voltage_scale") << sc;
  for (int k = 0; k < channels; ++k) {
    const fs::path p = dir / ("in_voltage" + std::to_string(k) + "_raw");
    int fd = ::open(p.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw std::system_error(errno, std::generic_category(), p.string());
    fds_.push_back(fd);
    set(k, 0);
  }
}

FakeIioDevice::~FakeIioDevice() {
  for (int fd : fds_)
    if (fd >= 0) ::close(fd);
}

void FakeIioDevice::set_text(int channel, const std::string& text) {
  const int fd = fds_.at(static_cast<std::size_t>(channel));
  if (::ftruncate(fd, 0) != 0 ||
      ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    throw std::system_error(errno, std::generic_category(), "write channel");
}

void FakeIioDevice::set(int channel, long value) {
  char text[16];
  // Fixed width: an in-place update never leaves the file shorter or empty.
  const int n = std::snprintf(text, sizeof text, "%8ld\n", value);
  const int fd = fds_.at(static_cast<std::size_t>(channel));
  if (::pwrite(fd, text, static_cast<std::size_t>(n), 0) != n)
    throw std::system_error(errno, std::generic_category(), "write channel");
}

void FakeIioDevice::remove() {
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

}  // namespace glovebridge::sim
