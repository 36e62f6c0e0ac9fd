#pragma once
// Poses for glovectl view / record, from wherever they come:
//   json FILE|-   JSON lines: glovebridge's own (angles/ratios keyed by name) or
//                 glovectl hid/can --json's (arrays); a malformed line is skipped,
//                 reported with FILE:LINE and counted
//   play FILE     a joint CSV recording through the simulated glove and the
//                 estimator (the same path as glovebridge --play)
//   hid / can     this glovectl's own `hid --json` / `can --json` run as a child
//                 with `reader_args` (a device, a report file, a candump log on
//                 stdin): the view shows what those commands decode, with their
//                 checks and their errors
#include <cstdint>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glovebridge/hal/pose.hpp"
#include "glovebridge/model/model_spec.hpp"

namespace CLI {
class App;
}

namespace glovebridge::glovectl {

class PoseStream {
 public:
  virtual ~PoseStream() = default;
  // The next pose, waiting for it as long as it takes; nullopt at the end.
  virtual std::optional<hal::Pose> next() = 0;
  virtual std::uint64_t malformed() const { return 0; }
  // Why the stream ended early (a reader that failed), empty when it just ended.
  virtual std::string failure() { return ""; }
};

struct PoseStreamOptions {
  std::string from;                      // json | play | hid | can
  std::string file;                      // "-" = stdin (json only)
  bool realtime = true;                  // pace a file by its time stamps
  std::vector<std::string> reader_args;  // hid / can: the reader's own options
};

// Where a command's poses come from, as its command line says: --from, the
// input file, and --reader's one string (the hid / can reader's options).
struct PoseSourceArgs {
  std::string from = "json", file = "-", reader;
};
// --from, FILE and --reader into a (glovectl view and record take the same).
void add_pose_source_options(CLI::App* cmd, PoseSourceArgs& a);

// The stream's options from the command line's: --reader split at white space.
// Throws std::invalid_argument for a file given to hid/can or a --reader given
// to json/play.
PoseStreamOptions pose_stream_options(const PoseSourceArgs& a, bool realtime);

std::unique_ptr<PoseStream> open_pose_stream(const PoseStreamOptions& opt,
                                             const model::ModelSpec& model);

// One JSON line (either shape) into a pose; throws std::runtime_error with the reason.
hal::Pose parse_pose_line(const std::string& line, const std::vector<std::string>& motions);

}  // namespace glovebridge::glovectl
