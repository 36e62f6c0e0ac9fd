#pragma once
// `sink json`: one JSON object per pose on stdout (or a file descriptor), the
// main job's output. Names come from the model (motions) and the CSV format
// (joints). When stdout is a terminal a compact live view is drawn instead,
// unless view=json.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/pose_sink.hpp"

namespace glovebridge::hal::outputs {

class JsonLinesSink final : public hal::PoseSink {
 public:
  JsonLinesSink(std::FILE* out, std::vector<std::string> motion_names);
  void publish(const hal::Pose& pose) override;
  hal::SinkStats stats() const override { return stats_; }
  std::string describe() const override { return "JSON lines on stdout"; }
  bool closed() const override { return closed_; }

 private:
  std::FILE* out_;
  int fd_;  // out_'s descriptor: the lines are written to it directly
  std::vector<std::string> motions_;
  std::vector<char> line_;  // room for the longest line, allocated once
  hal::SinkStats stats_;
  bool closed_ = false;
};

// After a failed write or flush of `out`: true (and says so on stderr, once per
// sink, naming `what`) when the reader is gone for good: EPIPE (a pipe's
// reader exited, e.g. `| head -1`), EIO or ENXIO (the terminal was closed).
// Other errors (EAGAIN, EINTR, ENOSPC on a file) are counted and retried.
bool output_gone(std::FILE* out, int err, const char* what);
// Writes all n bytes at p to fd (retrying after EINTR and partial writes):
// 0, or the errno of the write that failed (EIO for one that wrote nothing).
int write_whole(int fd, const char* p, std::size_t n);

// Formats one pose as a JSON object (no newline) at the end of `out`; the sink
// reuses one buffer, so a pose allocates nothing once it is large enough.
void append_pose_json(std::string& out, const hal::Pose& pose,
                      const std::vector<std::string>& motion_names);
// The same written at `out`, which has room for pose_json_room(motion_names)
// characters; returns the end. The sink's way: no string, no allocation.
std::size_t pose_json_room(const std::vector<std::string>& motion_names);
char* write_pose_json(char* out, const hal::Pose& pose,
                      const std::vector<std::string>& motion_names);
// The same as a new string; for tests and other callers.
std::string pose_json(const hal::Pose& pose, const std::vector<std::string>& motion_names);

}  // namespace glovebridge::hal::outputs
