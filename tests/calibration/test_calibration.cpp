// Eq. 4 calibration: the least-squares fit, the atomic store, the button/LED
// flow, and the whole flow end to end on a PTY glove with a pipe as the button.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <mutex>
#include <thread>

#include "glovebridge/calibration/calibration_flow.hpp"
#include "glovebridge/calibration/calibration_model.hpp"
#include "glovebridge/hal/inputs/serial_glove_source.hpp"
#include "glovebridge/sim/serial_glove_pty.hpp"
#include "temp_dir.hpp"

namespace glovebridge::calibration {

using namespace hal;
using namespace hal::inputs;
using testing::TempDir;

namespace {
// A glove whose finger f reads counts = base[f] + slope[f] * angle.
const double kBase[5] = {500, 800, 1000, 700, 600};
const double kSlope[5] = {20, 25, 30, 22, 18};
CalibrationPoint at(double angle, double noise = 0) {
  CalibrationPoint p;
  p.angle_deg = angle;
  for (std::size_t f = 0; f < 5; ++f)
    p.counts[f] = kBase[f] + kSlope[f] * angle + noise * ((f % 2) ? 1 : -1);
  return p;
}
}  // namespace

TEST(CalibrationFit, RecoversAnExactLine) {
  auto r = fit_calibration({at(0), at(30), at(60), at(90)});
  for (std::size_t f = 0; f < 5; ++f) {
    EXPECT_NEAR(r.gain[f], 1.0 / kSlope[f], 1e-12);
    EXPECT_NEAR(r.offset[f], -kBase[f] / kSlope[f], 1e-9);
    EXPECT_NEAR(r.rms_deg[f], 0, 1e-9);
  }
}

TEST(CalibrationFit, LeastSquaresWithNoiseMatchesTheClosedForm) {
  // Points off the line by +-d alternating: the fit is the normal-equation one.
  std::vector<CalibrationPoint> pts = {at(0, 10), at(30, -10), at(60, 10), at(90, -10)};
  auto r = fit_calibration(pts);
  for (std::size_t f = 0; f < 5; ++f) {
    double mx = 0, my = 0;
    for (auto& p : pts) {
      mx += p.counts[f] / 4;
      my += p.angle_deg / 4;
    }
    double sxy = 0, sxx = 0;
    for (auto& p : pts) {
      sxy += (p.counts[f] - mx) * (p.angle_deg - my);
      sxx += (p.counts[f] - mx) * (p.counts[f] - mx);
    }
    EXPECT_NEAR(r.gain[f], sxy / sxx, 1e-12);
    EXPECT_NEAR(r.offset[f], my - sxy / sxx * mx, 1e-9);
    EXPECT_GT(r.rms_deg[f], 0.1);
  }
}

TEST(CalibrationFit, RefusesADeadSensorAndTooFewAngles) {
  auto pts = std::vector<CalibrationPoint>{at(0), at(30), at(60), at(90)};
  for (auto& p : pts) p.counts[3] = 1234;  // ring sensor never moves
  try {
    fit_calibration(pts);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ring"), std::string::npos);
  }
  EXPECT_THROW(fit_calibration({at(30), at(30)}), std::invalid_argument);
}

TEST(CalibrationStore, AtomicWriteAndReadBack) {
  TempDir dir;
  auto r = fit_calibration({at(0), at(30), at(60), at(90)});
  r.grip = {3000, 3100, 3200, 3300, 3400};
  r.has_grip = true;
  const std::string path = dir / "calibration.json";
  std::ofstream(path) << "old contents";
  save_calibration(r, path);
  auto back = load_calibration(path);
  EXPECT_EQ(back.gain, r.gain);
  EXPECT_EQ(back.offset, r.offset);
  EXPECT_EQ(back.points.size(), 4u);
  EXPECT_TRUE(back.has_grip);
  EXPECT_EQ(back.grip, r.grip);
  // Nothing but the target is left in the folder (no temp files).
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
  EXPECT_THROW(save_calibration(r, dir / "no/such/folder/c.json"), std::runtime_error);
  std::ofstream(dir / "bad.json") << "{\"format\":\"other\"}";
  EXPECT_THROW(load_calibration(dir / "bad.json"), std::runtime_error);
}

// The readings CSV through hal::append_shortest / append_fixed instead of its
// own snprintf "%g" / "%.3f": the same bytes for the angles the flow holds,
// and an angle "%g" would have cut to 6 digits now reads back as given.
TEST(CalibrationStore, ReadingsCsvIsWhatPrintfWroteForTheUsualAngles) {
  TempDir dir;
  CalibrationResult r;
  r.points = {{0, {100, 200.5, 300.25, 400.125, 4095}},
              {30, {1.0005, 2, 3, 4, 5}},
              {90, {0, 0, 0, 0, 0}},
              {22.5, {1, 2, 3, 4, 5}}};
  std::string want = "# eq. 4 readings captured by the glovebridge calibration flow\n";
  want += "mcp_deg,thumb,index,middle,ring,little\n";
  char buf[64];
  for (const auto& p : r.points) {
    std::snprintf(buf, sizeof buf, "%g", p.angle_deg);
    want += buf;
    for (double c : p.counts) {
      std::snprintf(buf, sizeof buf, ",%.3f", c);
      want += buf;
    }
    want += "\n";
  }
  const std::string path = dir / "readings.csv";
  save_calibration_readings(r, path);
  std::ifstream in(path);
  const std::string got((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(got, want);
  r.points = {{22.123456789, {1, 2, 3, 4, 5}}};
  save_calibration_readings(r, path);
  std::ifstream again(path);
  std::string line;
  for (int i = 0; i < 3; ++i) std::getline(again, line);
  EXPECT_EQ(line, "22.123456789,1.000,2.000,3.000,4.000,5.000");  // "%g": 22.1235
}

TEST(CalibrationFlow, StepsPromptsAndLed) {
  CalibrationOptions o;
  o.settle_ms = 100;
  o.capture_ms = 200;
  o.min_frames = 3;
  CalibrationFlow flow(o);
  EXPECT_EQ(flow.steps(), 5);
  std::uint64_t t = 0;
  auto run_step = [&](double angle, bool give_frames) {
    EXPECT_EQ(flow.phase(), CalibrationFlow::Phase::waiting);
    EXPECT_EQ(flow.led(), LedPattern::calibrate_step);
    flow.press(t);
    EXPECT_EQ(flow.led(), LedPattern::capturing);
    for (int i = 0; i < 40; ++i, t += 10000) {  // 400 ms at 100 Hz
      RawFrame f;
      for (std::size_t k = 0; k < 5; ++k)
        f.counts[k] = static_cast<std::uint16_t>(std::lround(kBase[k] + kSlope[k] * angle));
      // Frames during the settle time must not count: make them wrong.
      if (flow.phase() == CalibrationFlow::Phase::settling) f.counts.fill(4000);
      if (give_frames) flow.frame(f);
      flow.tick(t);
    }
  };
  EXPECT_NE(flow.prompt().find("step 1/5"), std::string::npos);
  EXPECT_NE(flow.prompt().find("0 deg"), std::string::npos);
  run_step(0, true);
  EXPECT_EQ(flow.step(), 2);
  run_step(30, false);  // the glove stalled: the step is asked again
  EXPECT_EQ(flow.step(), 2);
  EXPECT_NE(flow.error().find("only 0 frames"), std::string::npos);
  run_step(30, true);
  run_step(60, true);
  run_step(90, true);
  EXPECT_NE(flow.prompt().find("grip"), std::string::npos);
  run_step(110, true);
  ASSERT_EQ(flow.phase(), CalibrationFlow::Phase::done) << flow.error();
  EXPECT_EQ(flow.led(), LedPattern::running);
  const auto& r = *flow.result();
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(r.gain[k], 1.0 / kSlope[k], 2e-3);
  EXPECT_TRUE(r.has_grip);
  EXPECT_NEAR(r.grip[2], kBase[2] + kSlope[2] * 110, 1);
  EXPECT_EQ(r.points.size(), 4u);  // the grip is not a point of the line
}

TEST(CalibrationFlow, MotionStepsCaptureEachOfTheModelsMotions) {
  // After the eq. 4 steps, one capture per motion: every frame from the press
  // to the end of motion_ms, in order; a stalled glove asks for it again.
  CalibrationOptions o;
  o.settle_ms = 100;
  o.capture_ms = 200;
  o.min_frames = 3;
  o.motions = {"grip/screwdriver", "pinch"};
  o.motion_ms = 1000;
  o.motion_min_frames = 50;
  CalibrationFlow flow(o);
  EXPECT_EQ(flow.steps(), 7);
  std::uint64_t t = 0;
  auto line = [](double angle) {
    RawFrame f;
    for (std::size_t k = 0; k < 5; ++k)
      f.counts[k] = static_cast<std::uint16_t>(std::lround(kBase[k] + kSlope[k] * angle));
    return f;
  };
  for (double angle : {0.0, 30.0, 60.0, 90.0, 110.0}) {
    flow.press(t);
    for (int i = 0; i < 40; ++i, t += 10000) {
      RawFrame f = line(angle);
      f.t_us = t;
      flow.frame(f);
      flow.tick(t);
    }
  }
  ASSERT_EQ(flow.phase(), CalibrationFlow::Phase::waiting) << flow.error();
  ASSERT_TRUE(flow.result()) << "the eq. 4 line is fitted before the motions";
  EXPECT_EQ(flow.step(), 6);
  EXPECT_NE(flow.prompt().find("step 6/7: open the hand, press, then make the grasp of "
                               "grip/screwdriver"),
            std::string::npos)
      << flow.prompt();
  // Frames while waiting for the press are not the grasp.
  RawFrame early = line(0);
  early.t_us = t;
  flow.frame(early);
  t += 10000;
  // own_stamps: the frames carry a time of their own (a recording's, from 0),
  // not the caller's clock: every one given while capturing is kept.
  auto grasp = [&](int frames, int start_count, bool own_stamps = false) {
    flow.press(t);
    EXPECT_EQ(flow.led(), LedPattern::capturing);
    EXPECT_NE(flow.prompt().find("grasp now"), std::string::npos);
    for (int i = 0; i < 110; ++i, t += 10000) {  // 1.1 s at 100 Hz
      RawFrame f;
      f.counts.fill(static_cast<std::uint16_t>(start_count + i));
      f.t_us = own_stamps ? static_cast<std::uint64_t>(i) * 13333 : t;
      if (i < frames) flow.frame(f);
      flow.tick(t);
    }
  };
  grasp(30, 1000);  // the glove stalled after 30 frames
  EXPECT_EQ(flow.step(), 6);
  EXPECT_NE(flow.error().find("only 30 frames of grip/screwdriver"), std::string::npos);
  grasp(200, 1000);
  EXPECT_EQ(flow.step(), 7);
  grasp(200, 2000, true);
  ASSERT_EQ(flow.phase(), CalibrationFlow::Phase::done) << flow.error();
  ASSERT_EQ(flow.motions().size(), 2u);
  const MotionFrames& g = flow.motions()[0];
  EXPECT_EQ(g.motion, "grip/screwdriver");
  // The press's frame and the next 99 (1 s at 100 Hz) up to the capture's end.
  ASSERT_GE(g.frames.size(), 100u);
  ASSERT_LE(g.frames.size(), 101u);
  EXPECT_EQ(g.frames.front().counts[0], 1000);
  for (std::size_t i = 1; i < g.frames.size(); ++i)
    EXPECT_EQ(g.frames[i].counts[0], g.frames[i - 1].counts[0] + 1);
  EXPECT_EQ(flow.motions()[1].motion, "pinch");
  EXPECT_EQ(flow.motions()[1].frames.front().counts[3], 2000);
  EXPECT_EQ(flow.motions()[1].frames.size(), g.frames.size());
}

TEST(CalibrationFlow, DeadSensorEndsInFault) {
  CalibrationOptions o;
  o.grip = false;
  o.settle_ms = 0;
  o.capture_ms = 50;
  o.min_frames = 1;
  CalibrationFlow flow(o);
  std::uint64_t t = 0;
  for (int step = 0; step < 4; ++step) {
    flow.press(t);
    for (int i = 0; i < 10; ++i, t += 10000) {
      RawFrame f;
      f.counts = {static_cast<std::uint16_t>(100 + 300 * step), 2000, 2000, 2000, 2000};
      flow.frame(f);
      flow.tick(t);
    }
  }
  EXPECT_EQ(flow.phase(), CalibrationFlow::Phase::failed);
  EXPECT_EQ(flow.led(), LedPattern::fault);
  EXPECT_NE(flow.error().find("index"), std::string::npos);
}

namespace {

// Forwards to the real source and remembers the last frame the flow was given,
// so the test presses only once the new pose is on the line (frames come in
// order: every later frame carries it too).
class WatchedSource final : public GloveSource {
 public:
  explicit WatchedSource(GloveSource& inner) : inner_(inner) {}
  ReadResult read(RawFrame& out, int timeout_ms) override {
    const ReadResult r = inner_.read(out, timeout_ms);
    if (r == ReadResult::frame) {
      std::lock_guard<std::mutex> lock(mu_);
      last_ = out.counts;
      cv_.notify_all();
    }
    return r;
  }
  SourceStats stats() const override { return inner_.stats(); }
  std::string describe() const override { return inner_.describe(); }
  // Waits (bounded) until a frame with these counts was read.
  bool wait_for(const std::array<std::uint16_t, 5>& counts, std::chrono::milliseconds limit) {
    std::unique_lock<std::mutex> lock(mu_);
    return cv_.wait_for(lock, limit, [&] { return last_ == counts; });
  }

 private:
  GloveSource& inner_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::array<std::uint16_t, 5> last_{};
};

// The prompts the flow said, waited on by the test thread.
struct Prompts {
  std::mutex mu;
  std::condition_variable cv;
  std::vector<std::string> said;
  void say(const std::string& s) {
    std::lock_guard<std::mutex> lock(mu);
    said.push_back(s);
    cv.notify_all();
  }
  // Waits (bounded) for a prompt at index `from` or later that `match` accepts;
  // returns its index + 1, or 0 on time-out.
  std::size_t wait_for(std::size_t from, const std::function<bool(const std::string&)>& match,
                       std::chrono::milliseconds limit) {
    std::unique_lock<std::mutex> lock(mu);
    std::size_t found = 0;
    cv.wait_for(lock, limit, [&] {
      for (std::size_t i = from; i < said.size(); ++i)
        if (match(said[i])) return (found = i + 1) != 0;
      return false;
    });
    return found;
  }
};

std::uint16_t s12(std::uint16_t v) { return static_cast<std::uint16_t>((v * 4095 + 127) / 255); }

}  // namespace

TEST(CalibrationFlow, EndToEndOnAPtyGloveWithAPipeButton) {
  // The wired DG5 emulator holds each pose's 8-bit readings; the test presses
  // "Enter" on a pipe for each step. The fitted line must match the readings
  // the glove gave (8-bit scaled to 12-bit), i.e. the whole chain is exact.
  // Every step waits on events (the prompt, the pose seen on the line), never
  // on the clock, so a busy machine only makes it slower.
  TempDir dir;
  glovebridge::sim::SerialGloveOptions go;
  go.link = dir / "tty";
  go.rate_hz = 200;
  glovebridge::sim::SerialGlovePty glove(go);
  auto pose = [](double angle) {
    std::array<std::uint16_t, 5> v{};
    for (std::size_t k = 0; k < 5; ++k) v[k] = static_cast<std::uint16_t>(20 + k * 5 + angle * 2);
    return v;
  };
  auto seen = [](const std::array<std::uint16_t, 5>& v) {
    std::array<std::uint16_t, 5> c{};
    for (std::size_t k = 0; k < 5; ++k) c[k] = s12(v[k]);
    return c;
  };
  glove.set_values(pose(0));
  glove.start();
  SerialSourceOptions so;
  so.device = glove.path();
  so.retry_ms = 50;
  so.silence_ms = 60000;  // no false loss while the machine is busy
  so.handshake_timeout_ms = 60000;
  SerialGloveSource serial(*find_layout("dg5"), so);
  WatchedSource src(serial);
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  TerminalButton button(p[0]);

  CalibrationOptions o;
  o.settle_ms = 50;
  o.capture_ms = 150;
  Prompts prompts;
  std::optional<CalibrationResult> result;
  std::string failure;
  std::atomic<bool> stop{false};
  std::thread runner([&] {
    try {
      result = run_calibration(
          src, button, nullptr, o, [&](const std::string& s) { prompts.say(s); }, &stop);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    prompts.say("runner ended");
  });
  const auto limit = std::chrono::seconds(30);
  const double angles[5] = {0, 30, 60, 90, 100};
  std::size_t at = 0;
  bool ok = true;
  for (std::size_t step = 0; step < 5 && ok; ++step) {
    glove.set_values(pose(angles[step]));
    ok = src.wait_for(seen(pose(angles[step])), limit);
    // Press whenever the flow waits for this step: again if a capture got too
    // few frames (the runner was starved) and the flow asks for the same pose.
    const std::string head = "step " + std::to_string(step + 1) + "/5: ";
    const std::string next_head =
        step + 1 < 5 ? "step " + std::to_string(step + 2) + "/5: " : "calibration done";
    bool moved = false;
    for (int tries = 0; ok && !moved && tries < 20; ++tries) {
      const std::size_t asked = prompts.wait_for(
          at,
          [&](const std::string& s) {
            return s.rfind(head, 0) == 0 && s.find("then press") != std::string::npos;
          },
          limit);
      ok = asked != 0;
      if (!ok) break;
      at = asked;
      ASSERT_EQ(::write(p[1], "\n", 1), 1);
      // The press moves the flow on, or it asks again (too few frames).
      const std::size_t after = prompts.wait_for(
          at,
          [&](const std::string& s) {
            return s.rfind(next_head, 0) == 0 || s.find("press again") != std::string::npos;
          },
          limit);
      ok = after != 0;
      if (!ok) break;
      {
        std::lock_guard<std::mutex> lock(prompts.mu);
        moved = prompts.said[after - 1].rfind(next_head, 0) == 0;
      }
      at = moved ? after - 1 : after;  // the next step's prompt is that one
    }
    ok = ok && moved;
  }
  stop = true;  // ends the runner if a step never completed
  runner.join();
  ::close(p[0]);
  ::close(p[1]);
  ASSERT_TRUE(ok) << "the flow never reached the next step; it said:\n"
                  << [&] {
                       std::string all;
                       for (const auto& s : prompts.said) all += s + "\n";
                       return all;
                     }();
  ASSERT_TRUE(result) << failure;
  for (std::size_t k = 0; k < 5; ++k) {
    // counts(angle) = round((20 + 5k + 2 angle) * 4095 / 255): nearly 32.1 counts per degree.
    const double c0 = std::round((20.0 + 5.0 * static_cast<double>(k)) * 4095 / 255);
    const double c90 = std::round((20.0 + 5.0 * static_cast<double>(k) + 180) * 4095 / 255);
    EXPECT_NEAR(result->gain[k], 90.0 / (c90 - c0), 1e-3) << k;
    EXPECT_NEAR(result->gain[k] * c0 + result->offset[k], 0, 0.2) << k;
    EXPECT_LT(result->rms_deg[k], 0.2);
  }
  EXPECT_TRUE(result->has_grip);
  ASSERT_FALSE(prompts.said.empty());
  EXPECT_NE(prompts.said.front().find("step 1/5"), std::string::npos);
  EXPECT_EQ(prompts.said[prompts.said.size() - 2], "calibration done");
}

TEST(CalibrationModel, ResultBecomesTheModelsEq4Block) {
  auto r = fit_calibration({at(0), at(30), at(60), at(90)});
  const glovebridge::model::Calibration c = to_model_calibration(r);
  for (std::size_t f = 0; f < 5; ++f) {
    // S = gain * counts + offset gives back the held angle.
    EXPECT_NEAR(c.gain[f] * at(60).counts[f] + c.offset[f], 60.0, 1e-9);
  }
}

}  // namespace glovebridge::calibration
