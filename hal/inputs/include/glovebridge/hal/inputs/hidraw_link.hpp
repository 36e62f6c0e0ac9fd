#pragma once
// hidraw backend: finds /dev/hidrawN by vendor/product id in sysfs (or takes a
// fixed node) and reads one input report per read(2), as the hidraw driver
// delivers them.
#include <optional>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/inputs/usb_link.hpp"

namespace glovebridge::hal::inputs {

struct HidrawLinkOptions {
  std::uint16_t vendor = 0x5D70;
  std::optional<std::uint16_t> product;  // any 5DT product when unset
  // Only this hand's gloves (product id bit 0: left), when set: the two
  // sources of a two-glove board find their own glove.
  std::optional<core::Hand> hand;
  std::string device;  // a fixed node; skips the sysfs lookup
  std::string sysfs_root = "/sys";
  std::string dev_root = "/dev";
};

class HidrawLink final : public UsbReportLink {
 public:
  explicit HidrawLink(HidrawLinkOptions options);
  ~HidrawLink() override;
  HidrawLink(const HidrawLink&) = delete;
  HidrawLink& operator=(const HidrawLink&) = delete;

  bool open(std::string& why) override;
  void close() override;
  bool is_open() const override { return fd_ >= 0; }
  Status read_report(std::uint8_t* buf, std::size_t cap, std::size_t& len, int timeout_ms) override;
  std::string describe() const override;
  // The product id of the open glove (from sysfs), if known.
  std::optional<std::uint16_t> product() const { return open_product_; }
  std::optional<std::uint16_t> open_product() const override { return open_product_; }

 private:
  HidrawLinkOptions opt_;
  int fd_ = -1;
  std::string open_path_;
  std::optional<std::uint16_t> open_product_;
};

}  // namespace glovebridge::hal::inputs
