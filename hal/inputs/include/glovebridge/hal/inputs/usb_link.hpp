#pragma once
// A USB report link: the transport under the 5DT USB source. Two backends read
// the same 64-byte input reports: hidraw (the kernel's HID driver does the USB
// work) and libusb (interrupt IN transfers, for boards without hidraw). Keeping
// the transport apart lets one source class own reconnects, the 2 s silence rule
// and the counters for both.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace glovebridge::hal::inputs {

class UsbReportLink {
 public:
  enum class Status {
    report,   // `len` bytes were read (maybe not 64: the caller drops and counts it)
    timeout,  // nothing within the timeout
    gone,     // the device went away (unplugged, node removed)
  };

  virtual ~UsbReportLink() = default;
  // Looks for the glove and opens it. Returns false (never throws) when it is not
  // there or cannot be opened; `why` then says why, for the log.
  virtual bool open(std::string& why) = 0;
  virtual void close() = 0;
  virtual bool is_open() const = 0;
  // Waits at most `timeout_ms` (>= 0) for one report. Only call when open.
  virtual Status read_report(std::uint8_t* buf, std::size_t cap, std::size_t& len,
                             int timeout_ms) = 0;
  virtual std::string describe() const = 0;
  // The product id of the open glove (bit 0: a left glove), when known.
  virtual std::optional<std::uint16_t> open_product() const { return std::nullopt; }
};

}  // namespace glovebridge::hal::inputs
