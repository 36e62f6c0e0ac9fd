// glovebridge-emit: drives one output sink with a known, deterministic pose
// sequence, so a shell script (for example under qemu with vcan0, dummy_hcd and
// hid-generic) can check what arrives on the other side.
//
//   glovebridge-emit --sink "can iface=vcan0" --count 200 --rate 100 --json
//
// --sink takes the rest of a board-file `sink` line. With --json every pose is
// printed as a JSON line before it is published; the final sink statistics go to
// stderr as one JSON line. SIGINT/SIGTERM stop it cleanly (the sink is destroyed,
// a managed gadget removed). Exit codes: 0 ok, 1 sink refused, 2 usage.
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/outputs/finger_curl.hpp"
#include "glovebridge/hal/outputs/output_factory.hpp"
#include "glovebridge/hal/pose_gestures.hpp"
#include "glovebridge/hal/stop_signal.hpp"

namespace {

using glovebridge::hal::Pose;

// Each joint moves on its own slow sine between about -10 and 100 degrees; three
// motions share the mix. Pose n is the same on every run.
Pose synthetic_pose(std::uint32_t n, std::uint64_t t_us) {
  Pose p;
  p.seq = n;
  p.t_us = t_us;
  for (int j = 0; j < glovebridge::hal::kJoints; ++j) {
    p.angle_deg[static_cast<std::size_t>(j)] =
        45.0f + 55.0f * std::sin(0.05f * static_cast<float>(n) + 0.4f * static_cast<float>(j));
  }
  const float a = 0.5f + 0.5f * std::sin(0.03f * static_cast<float>(n));
  p.motion_count = 3;
  p.ratio[0] = 0.6f * a;
  p.ratio[1] = 0.6f * (1.0f - a);
  p.ratio[2] = 0.4f;
  p.status = glovebridge::hal::kStatusSourceOk;
  glovebridge::hal::derive_gestures(p);  // curls from 0 degrees, no history
  return p;
}

void print_json(const Pose& p) {
  std::printf("{\"seq\":%u,\"t_us\":%llu,\"status\":%u,\"angles\":[", p.seq,
              static_cast<unsigned long long>(p.t_us), p.status);
  for (int j = 0; j < glovebridge::hal::kJoints; ++j) {
    std::printf("%s%.4f", j ? "," : "",
                static_cast<double>(p.angle_deg[static_cast<std::size_t>(j)]));
  }
  std::printf("],\"ratios\":[");
  for (int m = 0; m < p.motion_count; ++m) {
    std::printf("%s%.6f", m ? "," : "", static_cast<double>(p.ratio[static_cast<std::size_t>(m)]));
  }
  std::printf("],\"curl\":[");
  for (int f = 0; f < 5; ++f)
    std::printf("%s%.6f", f ? "," : "", static_cast<double>(glovebridge::hal::finger_curl(p, f)));
  std::printf("],\"gesture\":%d,\"fingers_open\":%u,\"fingers_closed\":%u,\"buttons\":%u}\n",
              p.gesture, p.fingers_open, p.fingers_closed, p.buttons);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Publish a deterministic pose sequence to one glovebridge output sink"};
  std::string spec;
  int count = 100;
  double rate = 100.0;
  int linger_ms = 200;
  bool json = false;
  app.add_option("--sink", spec, "a board-file sink line without 'sink', e.g. \"can iface=vcan0\"")
      ->required();
  app.add_option("--count", count, "number of poses (0: run until killed)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--rate", rate, "poses per second")->check(CLI::PositiveNumber);
  app.add_option("--linger-ms", linger_ms, "keep polling this long after the last pose")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--json", json, "print each pose as a JSON line");
  CLI11_PARSE(app, argc, argv);

  const glovebridge::hal::MonotonicClock sink_clock;  // outlives the sink
  std::unique_ptr<glovebridge::hal::PoseSink> sink;
  try {
    const auto board = glovebridge::hal::parse_board(
        "board emit\nsource synthetic\nsink " + spec + "\n", "--sink");
    sink = glovebridge::hal::outputs::make_output_sink(board.entries.back(), sink_clock);
  } catch (const glovebridge::hal::BoardError& e) {
    std::fprintf(stderr, "glovebridge-emit: %s\n", e.what());
    return 1;
  }
  if (!sink) {
    std::fprintf(stderr, "glovebridge-emit: --sink: unknown sink type in '%s'\n", spec.c_str());
    return 1;
  }
  std::fprintf(stderr, "glovebridge-emit: %s\n", sink->describe().c_str());

  // SIGINT/SIGTERM end the run normally, so the sink's destructor runs (the
  // hid-gadget sink removes its gadget there).
  const std::atomic<bool>& stop = *glovebridge::hal::stop_on_signals();
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const auto period = std::chrono::duration<double>(1.0 / rate);
  for (std::uint32_t n = 0; !stop && (count == 0 || n < static_cast<std::uint32_t>(count)); ++n) {
    const auto due = start + std::chrono::duration_cast<clock::duration>(period * n);
    while (clock::now() < due && !stop) {
      sink->poll();
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    const auto t_us = static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(clock::now() - start).count());
    const Pose p = synthetic_pose(n, t_us);
    if (json) print_json(p);
    sink->publish(p);
  }
  const auto end = clock::now() + std::chrono::milliseconds(linger_ms);
  while (clock::now() < end && !stop) {
    sink->poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const auto s = sink->stats();
  std::fprintf(stderr, "{\"sink\":\"%s\",\"sent\":%llu,\"dropped\":%llu,\"errors\":%llu}\n",
               sink->describe().c_str(), static_cast<unsigned long long>(s.sent),
               static_cast<unsigned long long>(s.dropped),
               static_cast<unsigned long long>(s.errors));
  return 0;
}
