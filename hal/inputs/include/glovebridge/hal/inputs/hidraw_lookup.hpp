#pragma once
// Finds hidraw nodes by USB vendor and product id the way udev would: every
// /sys/class/hidraw/hidrawN/device/uevent holds a line HID_ID=BUS:VVVVVVVV:PPPPPPPP
// (hex). The sysfs and /dev roots are parameters so tests can point them at a fake
// tree (sim/glove_emulators builds one).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace glovebridge::hal::inputs {

struct HidrawNode {
  std::string name;      // "hidraw3"
  std::string dev_path;  // dev_root + "/hidraw3"
  std::uint16_t vendor = 0;
  std::uint16_t product = 0;
  std::string hid_name;  // HID_NAME= from the uevent, if any
};

// Parses "0003:00005D70:00000010"; nullopt when malformed.
struct HidId {
  std::uint32_t bus = 0;
  std::uint16_t vendor = 0;
  std::uint16_t product = 0;
};
std::optional<HidId> parse_hid_id(const std::string& value);

// All hidraw nodes whose vendor matches and, when given, whose product matches,
// sorted by name. A missing or unreadable sysfs tree gives an empty list.
std::vector<HidrawNode> find_hidraw(const std::string& sysfs_root, const std::string& dev_root,
                                    std::uint16_t vendor, std::optional<std::uint16_t> product);

}  // namespace glovebridge::hal::inputs
