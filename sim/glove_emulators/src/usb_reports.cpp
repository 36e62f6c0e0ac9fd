#include "glovebridge/sim/usb_reports.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <system_error>

namespace glovebridge::sim {
namespace fs = std::filesystem;

std::vector<std::uint8_t> make_usb_report(const std::array<std::uint16_t, 5>& counts) {
  std::vector<std::uint8_t> r(64, 0);
  for (int w = 0; w < 16; ++w) {
    const std::uint16_t v =
        (w % 3 == 0 && w / 3 < 5) ? counts[static_cast<std::size_t>(w / 3)] : std::uint16_t{0x0800};
    r[static_cast<std::size_t>(2 * w)] = static_cast<std::uint8_t>(v >> 8);
    r[static_cast<std::size_t>(2 * w + 1)] = static_cast<std::uint8_t>(v & 0xFF);
  }
  return r;
}

std::array<std::uint16_t, 5> synthetic_counts(double t_s, double period_s, int lo, int hi) {
  std::array<std::uint16_t, 5> c{};
  for (std::size_t f = 0; f < c.size(); ++f) {
    const double phase = 2 * std::numbers::pi * (t_s / period_s) - 0.3 * static_cast<double>(f);
    const double x = 0.5 - 0.5 * std::cos(phase);
    c[f] = static_cast<std::uint16_t>(std::lround(lo + (hi - lo) * x));
  }
  return c;
}

std::vector<hal::inputs::RecordedReport> generate_reports(const ReportGenOptions& o) {
  std::vector<hal::inputs::RecordedReport> out;
  std::uint64_t t = 1000000;
  const auto period = static_cast<std::uint64_t>(1e6 / o.rate_hz);
  for (int i = 0; i < o.count; ++i) {
    if (i == o.gap_at) t += static_cast<std::uint64_t>(o.gap_ms) * 1000u;
    auto r = make_usb_report(synthetic_counts(static_cast<double>(t) / 1e6));
    if (o.bad_every > 0 && (i + 1) % o.bad_every == 0) r.pop_back();
    out.push_back({t, r});
    t += period;
  }
  return out;
}

void write_report_file(const std::string& path,
                       const std::vector<hal::inputs::RecordedReport>& reports) {
  std::ofstream f(path);
  if (!f) throw std::system_error(errno, std::generic_category(), path);
  hal::inputs::write_report_header(f);
  for (const auto& r : reports)
    hal::inputs::write_report_line(f, r.t_us, r.bytes.data(), r.bytes.size());
}

FakeHidrawTree::FakeHidrawTree(std::string root) : root_(std::move(root)) {
  fs::create_directories(fs::path(root_) / "sys" / "class" / "hidraw");
  fs::create_directories(fs::path(root_) / "dev");
}

FakeHidrawTree::~FakeHidrawTree() {
  for (auto& d : devs_)
    if (d.fd >= 0) ::close(d.fd);
}

void FakeHidrawTree::add_uevent(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(sysfs_root()) / "class" / "hidraw" / name / "device";
  fs::create_directories(dir);
  std::ofstream(dir / "uevent") << text;
}

void FakeHidrawTree::plug(const std::string& name, std::uint16_t vendor, std::uint16_t product,
                          const std::string& hid_name) {
  char id[64];
  std::snprintf(id, sizeof id, "HID_ID=0003:%08X:%08X\n", vendor, product);
  add_uevent(name, "DRIVER=hid-generic\n" + std::string(id) + "HID_NAME=" + hid_name +
                       "\nHID_PHYS=usb-sim/input0\n");
  const std::string node = dev_root() + "/" + name;
  ::unlink(node.c_str());
  if (::mkfifo(node.c_str(), 0600) != 0)
    throw std::system_error(errno, std::generic_category(), "mkfifo " + node);
  // O_RDWR so the open does not wait for a reader; closing it later is the "unplug".
  int fd = ::open(node.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw std::system_error(errno, std::generic_category(), node);
  devs_.push_back({name, fd});
}

void FakeHidrawTree::send(const std::string& name, const std::vector<std::uint8_t>& report) {
  for (auto& d : devs_)
    if (d.name == name && d.fd >= 0) {
      if (::write(d.fd, report.data(), report.size()) != static_cast<ssize_t>(report.size()))
        throw std::system_error(errno, std::generic_category(), "write " + name);
      return;
    }
  throw std::runtime_error("FakeHidrawTree: no plugged device " + name);
}

void FakeHidrawTree::unplug(const std::string& name) {
  for (auto& d : devs_)
    if (d.name == name && d.fd >= 0) {
      ::close(d.fd);
      d.fd = -1;
    }
  std::error_code ec;
  fs::remove_all(fs::path(sysfs_root()) / "class" / "hidraw" / name, ec);
  fs::remove(fs::path(dev_root()) / name, ec);
}

}  // namespace glovebridge::sim
