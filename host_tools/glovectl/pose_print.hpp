#pragma once
// glovectl hid / can: one decoded pose as a JSON line or a human-readable line, the same for
// every decoder (`glovectl hid`, `glovectl can`), so scripts parse one shape:
//   {"source":"hid","hand":"right","seq":12,"status":1,"motion_count":3,"angles":[...15],"ratios":[...],"curl":[...5]}
// Angles in degrees (2 decimals), ratios and curls 0..1 (4 decimals).
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "glovebridge/hal/outputs/can_codec.hpp"
#include "glovebridge/hal/outputs/hid_report.hpp"

namespace CLI {
class App;
}

namespace glovebridge::glovectl {

using hal::kFingers;
using hal::kJoints;
using hal::kMaxMotionsOut;

struct PrintablePose {
  std::uint32_t seq = 0;
  std::uint8_t status = 0;
  std::uint8_t motion_count = 0;
  std::array<float, kJoints> angle_deg{};
  std::array<float, kMaxMotionsOut> ratio{};
  std::optional<std::array<float, kFingers>> curl;
  std::string source;                   // "hid" or "can" or "canfd"
  core::Hand hand = core::Hand::right;  // from the report id / the CAN base
};

PrintablePose printable(const hal::outputs::hid::DecodedPose& p);
PrintablePose printable(const hal::outputs::can::DecodedPose& p);

std::string to_json_line(const PrintablePose& p);
std::string to_text_line(const PrintablePose& p);
// "ok,calibrating" from the status bits (empty for 0).
std::string status_names(std::uint8_t status);

// What every decoder's options say about its output: the line form, and when
// it stops (--count poses, or --timeout-ms without input).
struct PrintOptions {
  bool json = false;
  long count = 0;  // 0: until interrupted / end of input
  int timeout_ms = 5000;

  std::string line(const PrintablePose& p) const {
    return json ? to_json_line(p) : to_text_line(p);
  }
  bool enough(std::uint64_t poses) const {
    return count > 0 && poses >= static_cast<std::uint64_t>(count);
  }
};
// --json, --count and --timeout-ms (whose help is timeout_help) into o.
void add_print_options(CLI::App* cmd, PrintOptions& o, const std::string& timeout_help);

}  // namespace glovebridge::glovectl
