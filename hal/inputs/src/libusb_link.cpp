#include "glovebridge/hal/inputs/libusb_link.hpp"

#include <libusb-1.0/libusb.h>

#include <cstdio>

#include "glovebridge/hal/inputs/fivedt_usb.hpp"

namespace glovebridge::hal::inputs {
namespace {

// The first interface with an interrupt IN endpoint; false if none.
bool find_interrupt_in(libusb_device* dev, int& interface, unsigned char& endpoint) {
  libusb_config_descriptor* cfg = nullptr;
  if (libusb_get_active_config_descriptor(dev, &cfg) != 0) return false;
  bool found = false;
  for (int i = 0; i < cfg->bNumInterfaces && !found; ++i) {
    const libusb_interface& itf = cfg->interface[i];
    for (int a = 0; a < itf.num_altsetting && !found; ++a) {
      const libusb_interface_descriptor& alt = itf.altsetting[a];
      for (int e = 0; e < alt.bNumEndpoints; ++e) {
        const libusb_endpoint_descriptor& ep = alt.endpoint[e];
        if ((ep.bmAttributes & LIBUSB_TRANSFER_TYPE_MASK) == LIBUSB_TRANSFER_TYPE_INTERRUPT &&
            (ep.bEndpointAddress & LIBUSB_ENDPOINT_DIR_MASK) == LIBUSB_ENDPOINT_IN) {
          interface = alt.bInterfaceNumber;
          endpoint = ep.bEndpointAddress;
          found = true;
          break;
        }
      }
    }
  }
  libusb_free_config_descriptor(cfg);
  return found;
}

std::string hex4(unsigned v) {
  char b[8];
  std::snprintf(b, sizeof b, "%04x", v & 0xFFFFu);
  return b;
}

}  // namespace

LibusbLink::LibusbLink(LibusbLinkOptions options) : opt_(options) {}

LibusbLink::~LibusbLink() {
  close();
  if (ctx_) libusb_exit(ctx_);
}

bool LibusbLink::open(std::string& why) {
  close();
  if (!ctx_) {
    int r = libusb_init(&ctx_);
    if (r != 0) {
      ctx_ = nullptr;
      why = std::string("libusb_init: ") + libusb_error_name(r);
      return false;
    }
  }
  libusb_device** list = nullptr;
  ssize_t n = libusb_get_device_list(ctx_, &list);
  if (n < 0) {
    why = std::string("libusb_get_device_list: ") + libusb_error_name(static_cast<int>(n));
    return false;
  }
  why = "no USB device " + hex4(opt_.vendor) + ":" +
        (opt_.product ? hex4(*opt_.product) : std::string("any"));
  for (ssize_t i = 0; i < n && !handle_; ++i) {
    libusb_device_descriptor d{};
    if (libusb_get_device_descriptor(list[i], &d) != 0) continue;
    if (d.idVendor != opt_.vendor || (opt_.product && d.idProduct != *opt_.product)) continue;
    if (opt_.hand && product_hand(d.idProduct) != *opt_.hand) {
      why = "no " + std::string(core::hand_name(*opt_.hand)) + "-hand glove (" + hex4(d.idVendor) +
            ":" + hex4(d.idProduct) + " is the other hand's)";
      continue;
    }
    int itf = -1;
    unsigned char ep = 0;
    if (!find_interrupt_in(list[i], itf, ep)) {
      why =
          "device " + hex4(d.idVendor) + ":" + hex4(d.idProduct) + " has no interrupt IN endpoint";
      continue;
    }
    libusb_device_handle* h = nullptr;
    int r = libusb_open(list[i], &h);
    if (r != 0) {
      why = std::string("libusb_open: ") + libusb_error_name(r);
      continue;
    }
    // The kernel's usbhid driver owns the interface; take it for this session
    // and give it back on release.
    libusb_set_auto_detach_kernel_driver(h, 1);
    r = libusb_claim_interface(h, itf);
    if (r != 0) {
      why = std::string("libusb_claim_interface: ") + libusb_error_name(r);
      libusb_close(h);
      continue;
    }
    handle_ = h;
    interface_ = itf;
    endpoint_ = ep;
    open_product_ = d.idProduct;
  }
  libusb_free_device_list(list, 1);
  if (!handle_) {
    // Debian's libusb keeps its device list from libudev and refreshes it only on
    // udevd's hotplug events; a board image without udevd would never see the
    // glove come back. A fresh context rescans, so the next try can find it.
    libusb_exit(ctx_);
    ctx_ = nullptr;
  }
  return handle_ != nullptr;
}

void LibusbLink::close() {
  if (!handle_) return;
  libusb_release_interface(handle_, interface_);
  libusb_close(handle_);
  handle_ = nullptr;
}

UsbReportLink::Status LibusbLink::read_report(std::uint8_t* buf, std::size_t cap, std::size_t& len,
                                              int timeout_ms) {
  int transferred = 0;
  // libusb treats a timeout of 0 as "wait forever": never pass it.
  unsigned int t = timeout_ms < 1 ? 1u : static_cast<unsigned int>(timeout_ms);
  int r =
      libusb_interrupt_transfer(handle_, endpoint_, buf, static_cast<int>(cap), &transferred, t);
  if (r == 0 || (r == LIBUSB_ERROR_TIMEOUT && transferred > 0)) {
    len = static_cast<std::size_t>(transferred);
    return Status::report;
  }
  if (r == LIBUSB_ERROR_TIMEOUT || r == LIBUSB_ERROR_INTERRUPTED) return Status::timeout;
  if (r == LIBUSB_ERROR_OVERFLOW) {
    // The device sent more than `cap`: report it as an over-long report so the
    // source drops and counts it.
    len = cap + 1;
    return Status::report;
  }
  return Status::gone;  // NO_DEVICE, IO, PIPE...: treat as unplugged and reopen
}

std::string LibusbLink::describe() const {
  if (handle_)
    return "libusb " + hex4(opt_.vendor) + ":" + hex4(open_product_) + " ep 0x" +
           hex4(endpoint_).substr(2);
  return "libusb " + hex4(opt_.vendor) + ":" +
         (opt_.product ? hex4(*opt_.product) : std::string("any")) + " (not connected)";
}

}  // namespace glovebridge::hal::inputs
