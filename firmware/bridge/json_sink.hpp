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

namespace glovebridge::bridge {

class JsonLinesSink final : public hal::PoseSink {
 public:
  JsonLinesSink(std::FILE* out, std::vector<std::string> motion_names);
  void publish(const hal::Pose& pose) override;
  hal::SinkStats stats() const override { return stats_; }
  std::string describe() const override { return "JSON lines on stdout"; }

 private:
  std::FILE* out_;
  std::vector<std::string> motions_;
  hal::SinkStats stats_;
};

// Formats one pose as a JSON object (no newline); used by the sink and tests.
std::string pose_json(const hal::Pose& pose, const std::vector<std::string>& motion_names);

}  // namespace glovebridge::bridge
