#include "frame_rig.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/glove_source.hpp"
#include "glovebridge/hal/outputs/json_sink.hpp"
#include "glovebridge/hal/outputs/output_factory.hpp"
#include "glovebridge/model/default_model.hpp"

namespace glovebridge::bridge::testing {
namespace {

// Frames from memory: every finger sweeps its range at its own pace (a hand
// opening and closing), 75 frames a second of timestamps. Never ends.
class SweepSource final : public hal::GloveSource {
 public:
  hal::ReadResult read(hal::RawFrame& out, int) override {
    ++n_;
    out.t_us = n_ * 13'333;
    for (int f = 0; f < hal::kFingers; ++f) {
      const std::uint64_t period = 150 + 37 * f;  // frames per sweep
      const std::uint64_t k = (n_ + 19 * f) % period;
      const std::uint64_t tri = k < period / 2 ? k : period - k;  // 0..period/2
      out.counts[f] = static_cast<std::uint16_t>(600 + tri * 2800 / (period / 2));
    }
    ++stats_.frames;
    return hal::ReadResult::frame;
  }
  hal::SourceStats stats() const override { return stats_; }
  std::string describe() const override { return "sweep frames from memory"; }

 private:
  std::uint64_t n_ = 0;
  hal::SourceStats stats_;
};

}  // namespace

struct FrameRig::Shared {
  std::atomic<std::uint64_t> pty_bytes{0};
};

FrameRig::FrameRig(const std::string& dir) : shared_(std::make_unique<Shared>()) {
  const model::ModelSpec& spec = model::default_model();
  pipeline_ = std::make_unique<Pipeline>(std::make_unique<SweepSource>(), spec, true);

  const std::string json_path = dir + "/frames.jsonl";
  json_ = std::fopen(json_path.c_str(), "w");
  if (!json_) throw std::runtime_error("frame rig: cannot write " + json_path);
  std::vector<std::string> names;
  for (const auto& m : spec.motions) names.push_back(m.name);
  pipeline_->add_sink(std::make_unique<hal::outputs::JsonLinesSink>(json_, names));

  const std::string board_text = "board frame-rig\nsource sim\nsink hid-file path=" + dir +
                                 "/hid.bin\nsink can-log path=" + dir +
                                 "/can.log\nsink opengloves pty=yes\n";
  const hal::Board board = hal::parse_board(board_text, "frame_rig");
  for (const hal::BoardEntry* e : board.all("sink")) {
    auto sink = hal::outputs::make_output_sink(*e, clock_);
    if (!sink) throw std::runtime_error("frame rig: no sink for " + e->type);
    if (auto* og = dynamic_cast<hal::outputs::OpenGlovesSink*>(sink.get())) opengloves_ = og;
    pipeline_->add_sink(std::move(sink));
  }
  if (!opengloves_) throw std::runtime_error("frame rig: no OpenGloves sink");

  // The game's side of the PTY, read on its own thread as the driver does.
  pty_reader_ = ::open(opengloves_->reader_path().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (pty_reader_ < 0 || ::pipe(stop_pipe_) != 0)
    throw std::runtime_error("frame rig: cannot open " + opengloves_->reader_path());
  drain_ = std::thread([this] {
    char buf[4096];
    pollfd fds[2] = {{pty_reader_, POLLIN, 0}, {stop_pipe_[0], POLLIN, 0}};
    for (;;) {
      if (::poll(fds, 2, -1) < 0) continue;
      if (fds[1].revents) return;
      const ssize_t n = ::read(pty_reader_, buf, sizeof buf);
      if (n > 0) shared_->pty_bytes += static_cast<std::uint64_t>(n);
    }
  });
}

FrameRig::~FrameRig() {
  if (drain_.joinable()) {
    const char stop = 1;
    [[maybe_unused]] const ssize_t w = ::write(stop_pipe_[1], &stop, 1);
    drain_.join();
  }
  pipeline_.reset();
  for (int fd : {pty_reader_, stop_pipe_[0], stop_pipe_[1]})
    if (fd >= 0) ::close(fd);
  if (json_) std::fclose(json_);
}

std::uint64_t FrameRig::pty_bytes() const { return shared_->pty_bytes; }

bool FrameRig::driver_says(const char* line) {
  const std::size_t n = std::strlen(line);
  return ::write(pty_reader_, line, n) == static_cast<ssize_t>(n);
}

}  // namespace glovebridge::bridge::testing
