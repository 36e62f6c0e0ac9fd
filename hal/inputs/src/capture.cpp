#include "glovebridge/hal/inputs/capture.hpp"

#include <nlohmann/json.hpp>
#include <ostream>

#include "glovebridge/hal/clock.hpp"

namespace glovebridge::hal::inputs {

int capture_frames(GloveSource& source, const CaptureOptions& o, std::ostream& out,
                   const std::atomic<bool>* stop) {
  const MonotonicClock clock;
  const std::uint64_t start = clock.now_us();
  std::uint64_t last_frame = start;
  long n = 0;
  out << nlohmann::ordered_json{{"event", "start"}, {"source", source.describe()}}.dump() << "\n"
      << std::flush;
  std::string reason;
  int code = kCaptureOk;
  RawFrame f;
  for (;;) {
    if (o.count > 0 && n >= o.count) {
      reason = "count";
      break;
    }
    const std::uint64_t now = clock.now_us();
    if (o.duration_ms > 0 && now - start >= static_cast<std::uint64_t>(o.duration_ms) * 1000u) {
      reason = "duration";
      break;
    }
    if (o.idle_ms > 0 && now - last_frame >= static_cast<std::uint64_t>(o.idle_ms) * 1000u) {
      reason = "idle";
      code = kCaptureIdle;
      break;
    }
    if (stop && stop->load()) {
      reason = "stopped";
      break;
    }
    const ReadResult r = source.read(f, 50);
    if (r == ReadResult::frame) {
      last_frame = clock.now_us();
      if (o.frames)
        out << nlohmann::ordered_json{{"event", "frame"},
                                      {"n", n},
                                      {"t_us", f.t_us},
                                      {"counts", f.counts}}
                   .dump()
            << "\n"
            << std::flush;
      ++n;
    } else if (r == ReadResult::lost) {
      out << nlohmann::ordered_json{{"event", "lost"}, {"t_us", clock.now_us()}}.dump() << "\n"
          << std::flush;
    } else if (r == ReadResult::ended) {
      reason = "ended";
      code = (o.count > 0 && n < o.count) ? kCaptureEnded : kCaptureOk;
      break;
    }
  }
  const SourceStats s = source.stats();
  out << nlohmann::ordered_json{{"event", "end"},       {"reason", reason},
                                {"frames", s.frames},   {"malformed", s.malformed},
                                {"resyncs", s.resyncs}, {"losses", s.losses}}
             .dump()
      << "\n"
      << std::flush;
  return code;
}

}  // namespace glovebridge::hal::inputs
