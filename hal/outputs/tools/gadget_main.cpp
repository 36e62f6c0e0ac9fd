// glovebridge-gadget: create or remove the glovebridge USB HID gadget through
// configfs, for init scripts and tests (the bridge can also manage it itself
// with `sink hid-gadget manage=yes`).
//
//   glovebridge-gadget up [--udc NAME] [--vid 0x1d6b] [--pid 0x0104] [--name glovebridge]
//   glovebridge-gadget down [--name glovebridge]
//   glovebridge-gadget descriptor            # print the report descriptor as hex (a line per hand)
//   --hands right|left|both                  # one HID interface per hand (default right)
//
// Exit codes: 0 ok, 1 failure (message on stderr), 2 usage; `down` with no gadget is 0.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "glovebridge/hal/outputs/hid_report.hpp"
#include "glovebridge/hal/outputs/usb_gadget.hpp"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: glovebridge-gadget up|down|descriptor [--udc NAME] [--vid N] [--pid N]\n"
               "                          [--name NAME] [--configfs PATH] [--serial S]\n"
               "                          [--hands right|left|both]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace glovebridge::hal;
  using namespace glovebridge::hal::outputs;
  if (argc < 2) return usage();
  const std::string cmd = argv[1];
  GadgetConfig c;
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
    } else {
      return usage();
    }
  }
  try {
    if (cmd == "up") {
      for (const auto& path : gadget_up(c)) std::printf("%s\n", path.c_str());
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
