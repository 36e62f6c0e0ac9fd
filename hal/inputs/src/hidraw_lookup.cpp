#include "glovebridge/hal/inputs/hidraw_lookup.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace glovebridge::hal::inputs {
namespace fs = std::filesystem;

namespace {

bool parse_hex(const std::string& s, std::uint32_t& out) {
  if (s.empty() || s.size() > 8) return false;
  char* end = nullptr;
  unsigned long v = std::strtoul(s.c_str(), &end, 16);
  if (*end != '\0') return false;
  out = static_cast<std::uint32_t>(v);
  return true;
}

}  // namespace

std::optional<HidId> parse_hid_id(const std::string& value) {
  auto c1 = value.find(':');
  auto c2 = c1 == std::string::npos ? c1 : value.find(':', c1 + 1);
  if (c2 == std::string::npos) return std::nullopt;
  std::uint32_t bus = 0, vendor = 0, product = 0;
  if (!parse_hex(value.substr(0, c1), bus) ||
      !parse_hex(value.substr(c1 + 1, c2 - c1 - 1), vendor) ||
      !parse_hex(value.substr(c2 + 1), product) || vendor > 0xFFFF || product > 0xFFFF)
    return std::nullopt;
  return HidId{bus, static_cast<std::uint16_t>(vendor), static_cast<std::uint16_t>(product)};
}

std::vector<HidrawNode> find_hidraw(const std::string& sysfs_root, const std::string& dev_root,
                                    std::uint16_t vendor, std::optional<std::uint16_t> product) {
  std::vector<HidrawNode> out;
  std::error_code ec;
  fs::directory_iterator it(fs::path(sysfs_root) / "class" / "hidraw", ec);
  if (ec) return out;
  for (const auto& entry : it) {
    const std::string name = entry.path().filename().string();
    std::ifstream uevent(entry.path() / "device" / "uevent");
    if (!uevent) continue;
    std::optional<HidId> id;
    std::string hid_name, line;
    while (std::getline(uevent, line)) {
      if (line.rfind("HID_ID=", 0) == 0) id = parse_hid_id(line.substr(7));
      if (line.rfind("HID_NAME=", 0) == 0) hid_name = line.substr(9);
    }
    if (!id || id->vendor != vendor) continue;
    if (product && id->product != *product) continue;
    out.push_back({name, (fs::path(dev_root) / name).string(), id->vendor, id->product, hid_name});
  }
  std::sort(out.begin(), out.end(), [](const HidrawNode& a, const HidrawNode& b) {
    // hidraw10 after hidraw9: compare by length first.
    return a.name.size() != b.name.size() ? a.name.size() < b.name.size() : a.name < b.name;
  });
  return out;
}

}  // namespace glovebridge::hal::inputs
