#pragma once
// libusb-1.0 backend: opens the first device with the vendor (and product) id,
// detaches the kernel HID driver for the session, claims the interface that has
// an interrupt IN endpoint and reads reports with synchronous interrupt
// transfers, so each read is bounded by its timeout.
#include <optional>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/inputs/usb_link.hpp"

struct libusb_context;
struct libusb_device_handle;

namespace glovebridge::hal::inputs {

struct LibusbLinkOptions {
  std::uint16_t vendor = 0x5D70;
  std::optional<std::uint16_t> product;
  std::optional<core::Hand> hand;  // only this hand's gloves (product id bit 0: left)
};

class LibusbLink final : public UsbReportLink {
 public:
  explicit LibusbLink(LibusbLinkOptions options);
  ~LibusbLink() override;
  LibusbLink(const LibusbLink&) = delete;
  LibusbLink& operator=(const LibusbLink&) = delete;

  bool open(std::string& why) override;
  void close() override;
  bool is_open() const override { return handle_ != nullptr; }
  Status read_report(std::uint8_t* buf, std::size_t cap, std::size_t& len, int timeout_ms) override;
  std::string describe() const override;
  std::optional<std::uint16_t> open_product() const override {
    return handle_ ? std::optional<std::uint16_t>(open_product_) : std::nullopt;
  }

 private:
  LibusbLinkOptions opt_;
  libusb_context* ctx_ = nullptr;
  libusb_device_handle* handle_ = nullptr;
  int interface_ = -1;
  unsigned char endpoint_ = 0;
  std::uint16_t open_product_ = 0;
};

}  // namespace glovebridge::hal::inputs
