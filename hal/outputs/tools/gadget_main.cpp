// glovebridge-gadget: create or remove the glovebridge USB gadget through
// configfs, for init scripts and tests (the bridge can also manage its HID
// gadget itself with `sink hid-gadget manage=yes`).
//
//   glovebridge-gadget up [--udc NAME] [--vid 0x1d6b] [--pid 0x0104] [--name glovebridge]
//   glovebridge-gadget up --board FILE [--udc NAME]   # the functions the board's sinks use
//   glovebridge-gadget down [--name glovebridge]
//   glovebridge-gadget descriptor            # print the report descriptor as hex (a line per hand)
//   --hands right|left|both                  # one HID interface per hand (default right)
//   --acm N                                  # N serial ports (ACM, /dev/ttyGS0..), default 0
//   --board FILE                             # hands, HID or not, ids and serial ports from
//                                            # the board (sink hid-gadget, sink opengloves
//                                            # device=/dev/ttyGSN); replaces --hands and --acm
//
// `up` prints the device nodes of the functions (/dev/hidgN, then /dev/ttyGSN).
// Exit codes: 0 ok, 1 failure (message on stderr), 2 usage; `down` with no gadget is 0.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/outputs/gadget_board.hpp"
#include "glovebridge/hal/outputs/hid_report.hpp"
#include "glovebridge/hal/outputs/usb_gadget.hpp"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: glovebridge-gadget up|down|descriptor [--udc NAME] [--vid N] [--pid N]\n"
               "                          [--name NAME] [--configfs PATH] [--serial S]\n"
               "                          [--hands right|left|both] [--acm N] [--board FILE]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace glovebridge::hal;
  using namespace glovebridge::hal::outputs;
  if (argc < 2) return usage();
  const std::string cmd = argv[1];
  GadgetConfig c;
  std::string board;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage();
    const std::string v = argv[++i];
    if (a == "--udc") {
      c.udc = v;
    } else if (a == "--vid") {
      c.vendor_id = static_cast<std::uint16_t>(std::strtoul(v.c_str(), nullptr, 0));
    } else if (a == "--pid") {
      c.product_id = static_cast<std::uint16_t>(std::strtoul(v.c_str(), nullptr, 0));
    } else if (a == "--name") {
      c.name = v;
    } else if (a == "--configfs") {
      c.configfs = v;
    } else if (a == "--serial") {
      c.serial = v;
    } else if (a == "--hands" && (v == "right" || v == "left" || v == "both")) {
      c.hands = v == "both" ? hid::kBothHands : v == "left" ? hid::kLeftHand : hid::kRightHand;
    } else if (a == "--acm" && v.size() == 1 && v[0] >= '0' && v[0] < '0' + kMaxGadgetSerialPorts) {
      c.serial_ports = v[0] - '0';
    } else if (a == "--board") {
      board = v;
    } else {
      return usage();
    }
  }
  try {
    if (!board.empty()) c = gadget_config_from_board(load_board(board), c);
  } catch (const BoardError& e) {
    std::fprintf(stderr, "glovebridge-gadget: %s\n", e.what());
    return 1;
  }
  try {
    if (cmd == "up") {
      const GadgetNodes nodes = gadget_up(c);
      for (const auto& path : nodes.hid) std::printf("%s\n", path.c_str());
      for (const auto& path : nodes.serial) std::printf("%s\n", path.c_str());
      return 0;
    }
    if (cmd == "down") {
      if (!gadget_down(c)) std::fprintf(stderr, "no gadget named %s\n", c.name.c_str());
      return 0;
    }
    if (cmd == "descriptor") {
      // One line per interface (hand), right first.
      for (const glovebridge::core::HandMask h : {hid::kRightHand, hid::kLeftHand}) {
        if ((c.hands & h) == 0) continue;
        for (auto b : hid::report_descriptor(h)) std::printf("%02x", b);
        std::printf("\n");
      }
      return 0;
    }
  } catch (const GadgetError& e) {
    std::fprintf(stderr, "glovebridge-gadget: %s\n", e.what());
    return 1;
  }
  return usage();
}
