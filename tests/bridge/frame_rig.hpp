#pragma once
// The bridge's whole frame with every sink a board can have, for the
// whole-frame benchmark (benchmarks/bench_frame.cpp), its callgrind runner
// (benchmarks/frame_runner.cpp) and the allocation test
// (tests/bridge/test_frame_allocations.cpp): the shipped model, a source that
// hands over frames from memory, and the sinks built from board lines by the
// real factories, writing to files and a PTY in `dir`:
//   JSON lines to a file (the bridge's JsonLinesSink, as `sink json`),
//   sink hid-file path=DIR/hid.bin, sink can-log path=DIR/can.log,
//   sink opengloves pty=yes, whose PTY a reader thread here drains as a game
//   would (without one the sink discards its lines unwritten).
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/outputs/opengloves_sink.hpp"
#include "pipeline.hpp"

namespace glovebridge::bridge::testing {

class FrameRig {
 public:
  // Throws std::runtime_error if a sink cannot be made in `dir`.
  explicit FrameRig(const std::string& dir);
  ~FrameRig();
  FrameRig(const FrameRig&) = delete;
  FrameRig& operator=(const FrameRig&) = delete;

  // One frame: read, estimate, publish to every sink, poll them.
  void turn() { pipeline_->turn(0); }
  Pipeline& pipeline() { return *pipeline_; }
  // Bytes the OpenGloves reader has taken from the PTY so far.
  std::uint64_t pty_bytes() const;
  // The OpenGloves sink, and a line from the game's side of its PTY (as the
  // driver sends "Z" and force-feedback lines); false if it was not written whole.
  const hal::outputs::OpenGlovesSink& opengloves() const { return *opengloves_; }
  bool driver_says(const char* line);

 private:
  hal::MonotonicClock clock_;
  std::FILE* json_ = nullptr;
  std::unique_ptr<Pipeline> pipeline_;
  hal::outputs::OpenGlovesSink* opengloves_ = nullptr;
  int pty_reader_ = -1;
  int stop_pipe_[2] = {-1, -1};
  std::thread drain_;
  struct Shared;
  std::unique_ptr<Shared> shared_;
};

}  // namespace glovebridge::bridge::testing
