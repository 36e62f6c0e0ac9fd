// Writes what the CAN sink puts on the bus, for the DBC check: the real CanSink
// with its candump-log port (classic and FD layouts, default bases: 0x300 for
// the right hand, 0x310 for the left), each pose sent for the right hand and
// then for the left (as a two-glove board does), plus the poses it was given
// as JSON lines, one file each. Usage:
//   outputs_can_dbc_gen DIR     -> DIR/classic.log DIR/fd.log DIR/poses.jsonl
#include <cstdio>
#include <memory>
#include <string>

#include "glovebridge/hal/outputs/can_sink.hpp"
#include "glovebridge/hal/outputs/finger_curl.hpp"
#include "test_poses.hpp"

int main(int argc, char** argv) {
  using namespace glovebridge::hal;
  using namespace glovebridge::hal::outputs;
  if (argc != 2) {
    std::fprintf(stderr, "usage: outputs_can_dbc_gen DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  ManualClock clock;
  clock.set_us(1700000000000000ull);
  for (const char* name : {"classic", "fd"}) {
    const std::string path = dir + "/" + name + ".log";
    std::remove(path.c_str());
    can::Layout layout;
    layout.fd = std::string(name) == "fd";
    CanSink sink(make_candump_log_port(path, "vcan0", clock), layout, clock);
    for (std::uint32_t n = 0; n < 64; ++n) {
      Pose p = testing::make_pose(n, 1 + static_cast<int>(n % 8));
      sink.publish(p);
      p.hand = glovebridge::core::Hand::left;
      sink.publish(p);
      clock.advance_us(10000);
    }
    if (sink.stats().sent != 128) {
      std::fprintf(stderr, "%s: only %llu poses written\n", name,
                   static_cast<unsigned long long>(sink.stats().sent));
      return 1;
    }
  }
  std::FILE* out = std::fopen((dir + "/poses.jsonl").c_str(), "w");
  if (out == nullptr) return 1;
  for (std::uint32_t n = 0; n < 64; ++n) {
    const Pose p = testing::make_pose(n, 1 + static_cast<int>(n % 8));
    std::fprintf(out, "{\"seq\":%u,\"status\":%u,\"motion_count\":%u,\"angles\":[", p.seq, p.status,
                 p.motion_count);
    for (int j = 0; j < kJoints; ++j)
      std::fprintf(out, "%s%.6f", j ? "," : "", static_cast<double>(p.angle_deg[j]));
    std::fprintf(out, "],\"ratios\":[");
    for (int m = 0; m < p.motion_count; ++m)
      std::fprintf(out, "%s%.6f", m ? "," : "", static_cast<double>(p.ratio[m]));
    std::fprintf(out, "],\"gesture\":%d,\"buttons\":%u,\"fingers_open\":%u,\"fingers_closed\":%u",
                 p.gesture, p.buttons, p.fingers_open, p.fingers_closed);
    std::fprintf(out, ",\"curl\":[");
    for (int f = 0; f < kFingers; ++f)
      std::fprintf(out, "%s%.6f", f ? "," : "", static_cast<double>(finger_curl(p, f)));
    std::fprintf(out, "]}\n");
  }
  std::fclose(out);
  return 0;
}
