#include "glovebridge/calibration/calibration_flow.hpp"

#include <stdexcept>

#include "glovebridge/hal/clock.hpp"

namespace glovebridge::calibration {

CalibrationFlow::CalibrationFlow(CalibrationOptions options) : opt_(std::move(options)) {
  if (opt_.angles_deg.size() < 2)
    throw std::invalid_argument("calibration needs at least two angles");
}

int CalibrationFlow::eq4_steps() const {
  return static_cast<int>(opt_.angles_deg.size()) + (opt_.grip ? 1 : 0);
}

int CalibrationFlow::steps() const { return eq4_steps() + static_cast<int>(opt_.motions.size()); }

void CalibrationFlow::press(std::uint64_t t_us) {
  if (phase_ != Phase::waiting) return;  // presses while capturing are ignored
  // A motion is captured from the press on: the grasp starts at the open hand
  // the user holds when pressing, so there is nothing to settle.
  phase_ = on_motion_step() ? Phase::capturing : Phase::settling;
  phase_since_us_ = t_us;
  avg_.clear();
  motion_frames_.clear();
  error_.clear();  // a repeat that fails the same way again is said again
}

void CalibrationFlow::frame(const RawFrame& f) {
  if (phase_ != Phase::capturing) return;
  if (on_motion_step()) {
    // Every frame given while capturing, in order. A trajectory is resampled
    // by time, so once a source's time runs backwards (it restarted its
    // clock) the frames after are left out, and a capture left too short is
    // asked again. Frames are not compared with the press's time: a source's
    // stamps need not be the caller's clock (a recording's are its own).
    if (motion_frames_.empty() || f.t_us >= motion_frames_.back().t_us) motion_frames_.push_back(f);
  } else {
    avg_.add(f);
  }
}

void CalibrationFlow::tick(std::uint64_t t_us) {
  const auto ms = [&](int v) { return static_cast<std::uint64_t>(v) * 1000u; };
  if (phase_ == Phase::settling && t_us - phase_since_us_ >= ms(opt_.settle_ms)) {
    phase_ = Phase::capturing;
    phase_since_us_ = t_us;
  } else if (phase_ == Phase::capturing &&
             t_us - phase_since_us_ >= ms(on_motion_step() ? opt_.motion_ms : opt_.capture_ms)) {
    if (on_motion_step())
      finish_motion();
    else
      finish_capture();
  }
}

void CalibrationFlow::finish_motion() {
  const std::string& name = step_motion();
  if (motion_frames_.size() < static_cast<std::size_t>(opt_.motion_min_frames)) {
    phase_ = Phase::waiting;
    error_ = "only " + std::to_string(motion_frames_.size()) + " frames of " + name +
             " captured; press again";
    return;
  }
  error_.clear();
  captured_.push_back({name, std::move(motion_frames_)});
  motion_frames_.clear();
  ++step_;
  phase_ = step_ < steps() ? Phase::waiting : Phase::done;
}

void CalibrationFlow::finish_capture() {
  if (avg_.count() < static_cast<std::size_t>(opt_.min_frames)) {
    // Too few frames to trust (the glove stalled): ask for the same pose again.
    phase_ = Phase::waiting;
    error_ = "only " + std::to_string(avg_.count()) + " frames captured; press again";
    return;
  }
  error_.clear();
  const auto m = avg_.mean();
  std::array<double, kFingers> counts{};
  for (std::size_t i = 0; i < counts.size(); ++i) counts[i] = m[i];
  const auto n_angles = static_cast<int>(opt_.angles_deg.size());
  if (step_ < n_angles) {
    points_.push_back({opt_.angles_deg[static_cast<std::size_t>(step_)], counts});
  }
  const bool was_grip = step_ >= n_angles;
  ++step_;
  if (step_ < eq4_steps()) {
    phase_ = Phase::waiting;
    return;
  }
  // The eq. 4 line is fitted before the motions are asked for: a sensor that
  // did not move fails the flow here, not a minute later.
  try {
    CalibrationResult r = fit_calibration(points_);
    if (was_grip) {
      r.grip = counts;
      r.has_grip = true;
    }
    result_ = r;
    phase_ = step_ < steps() ? Phase::waiting : Phase::done;
  } catch (const std::exception& e) {
    error_ = e.what();
    phase_ = Phase::failed;
  }
}

std::string CalibrationFlow::prompt() const {
  const auto n_angles = static_cast<int>(opt_.angles_deg.size());
  const std::string head = "step " + std::to_string(step()) + "/" + std::to_string(steps()) + ": ";
  switch (phase_) {
    case Phase::waiting:
      if (on_motion_step())
        return head + "open the hand, press, then make the grasp of " + step_motion() +
               " and hold it";
      if (step_ < n_angles)
        return head + "bend every MCP (knuckle) joint to " +
               std::to_string(static_cast<int>(opt_.angles_deg[static_cast<std::size_t>(step_)])) +
               " deg, keep the PIP joints straight, then press";
      return head + "close the hand in a firm grip, then press";
    case Phase::settling:
    case Phase::capturing:
      if (on_motion_step()) return head + "grasp now (" + step_motion() + "), hold it...";
      return head + "hold still...";
    case Phase::done:
      return "calibration done";
    case Phase::failed:
      return "calibration failed: " + error_;
  }
  return "";
}

LedPattern CalibrationFlow::led() const {
  switch (phase_) {
    case Phase::waiting:
      return LedPattern::calibrate_step;
    case Phase::settling:
    case Phase::capturing:
      return LedPattern::capturing;
    case Phase::done:
      return LedPattern::running;
    case Phase::failed:
      return LedPattern::fault;
  }
  return LedPattern::off;
}

CalibrationResult run_calibration(GloveSource& source, Button& button, StatusLed* led,
                                  const CalibrationOptions& options,
                                  const std::function<void(const std::string&)>& say,
                                  const std::atomic<bool>* stop) {
  const hal::MonotonicClock clock;
  CalibrationFlow flow(options);
  hal::inputs::LedDriver driver(led);
  std::string last_prompt;
  RawFrame f;
  while (flow.phase() != CalibrationFlow::Phase::done &&
         flow.phase() != CalibrationFlow::Phase::failed) {
    if (stop && stop->load()) throw std::runtime_error("calibration aborted");
    if (flow.prompt() != last_prompt) {
      last_prompt = flow.prompt();
      if (!flow.error().empty() && flow.phase() == CalibrationFlow::Phase::waiting)
        say(flow.error());
      say(last_prompt);
    }
    // Drain the glove, then look at the button briefly; both bounded.
    hal::ReadResult r = source.read(f, 10);
    if (r == hal::ReadResult::frame) flow.frame(f);
    if (r == hal::ReadResult::ended)
      throw std::runtime_error("the glove source ended during calibration");
    if (r == hal::ReadResult::lost) say("glove lost; waiting for it to come back");
    if (auto ev = button.wait(0); ev && ev->pressed) flow.press(clock.now_us());
    const std::uint64_t now = clock.now_us();
    flow.tick(now);
    driver.show(flow.led(), flow.step());
    driver.update(now);
  }
  driver.show(flow.led(), flow.step());
  driver.update(clock.now_us());
  say(flow.prompt());
  if (flow.phase() == CalibrationFlow::Phase::failed) throw std::runtime_error(flow.error());
  return *flow.result();
}

}  // namespace glovebridge::calibration
