#include "glovebridge/hal/outputs/gadget_board.hpp"

#include <string>

namespace glovebridge::hal::outputs {
namespace {

// N of "/dev/ttyGSN", or -1 for any other device (a UART, a USB adapter).
int gadget_port(const std::string& device) {
  const std::string prefix = "/dev/ttyGS";
  if (device.compare(0, prefix.size(), prefix) != 0 || device.size() == prefix.size()) return -1;
  int n = 0;
  for (std::size_t i = prefix.size(); i < device.size(); ++i) {
    const char c = device[i];
    if (c < '0' || c > '9' || n > 1000) return -1;
    n = n * 10 + (c - '0');
  }
  return n;
}

}  // namespace

GadgetConfig gadget_config_from_board(const Board& board, GadgetConfig c) {
  c.hands = 0;
  for (const BoardEntry* s : board.sources()) c.hands |= core::hand_bit(source_hand(*s));
  if (c.hands == 0) c.hands = core::kRightHand;

  const BoardEntry* hid = board.find("sink", "hid-gadget");
  c.hid = hid != nullptr;
  if (hid != nullptr) {
    // The same keys and defaults as the bridge's own gadget (output_factory.cpp).
    if (c.udc.empty()) c.udc = hid->get_or("udc", "");
    c.vendor_id = static_cast<std::uint16_t>(hid->get_int("vid", c.vendor_id, 0, 0xFFFF));
    c.product_id = static_cast<std::uint16_t>(hid->get_int("pid", c.product_id, 0, 0xFFFF));
    c.serial = hid->get_or("serial", c.serial);
    c.name = hid->get_or("name", c.name);
  }

  // ttyGS0 .. the highest port a sink names: the kernel hands out the lowest
  // free port to each new ACM function, so N + 1 functions give ttyGSN.
  c.serial_ports = 0;
  for (const BoardEntry* e : board.all("sink")) {
    if (e->type != "opengloves") continue;
    const int port = gadget_port(e->get_or("device", ""));
    if (port < 0) continue;
    if (port >= kMaxGadgetSerialPorts)
      e->refuse("device=/dev/ttyGS" + std::to_string(port) + ": a USB gadget has ttyGS0 to ttyGS" +
                std::to_string(kMaxGadgetSerialPorts - 1));
    if (port + 1 > c.serial_ports) c.serial_ports = port + 1;
  }
  if (!c.hid && c.serial_ports == 0)
    throw BoardError(board.file +
                     ": no sink hid-gadget and no sink opengloves device=/dev/ttyGSN: nothing for "
                     "the USB gadget to carry");
  return c;
}

}  // namespace glovebridge::hal::outputs
