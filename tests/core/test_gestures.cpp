// Gestures (core/gestures.hpp): the 5DT numbering, hysteresis, OpenGloves'
// grab/pinch/trigger, the model file's gesture keys, the default model's hand
// frame, and the fixed-point detector against the double reference (curls
// within kCurlTol; states equal except within kCurlTol of a threshold).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "glovebridge/core/estimator.hpp"
#include "glovebridge/core/gestures.hpp"
#include "glovebridge/model/compile.hpp"
#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/gesture_config.hpp"
#include "glovebridge/model/model_file.hpp"
#include "glovebridge/reference/reference_gestures.hpp"
#include "glovebridge/sim/joint_csv.hpp"
#include "glovebridge/sim/sensor_model.hpp"

namespace glovebridge::core {

namespace {

constexpr double kCurlTol = 1e-4;  // Q16 steps plus the Q30 reciprocal's rounding

// Angles that give each finger the curl c[f] under the default frame (every
// joint of the finger at the same curl).
core::JointAngles angles_for(const std::array<double, 5>& c) {
  core::JointAngles a{};
  for (int j = 0; j < core::kJoints; ++j)
    a[j] = core::Q16::from_raw(
        static_cast<std::int32_t>(std::lround(c[j / 3] * core::kDefaultFullCurlDeg[j] * 65536.0)));
  return a;
}

core::Gestures run(const core::GestureConfig& cfg, core::GestureState& st,
                   const std::array<double, 5>& c) {
  core::Gestures g;
  core::detect_gestures(cfg, angles_for(c), st, g);
  return g;
}

core::Gestures once(const std::array<double, 5>& c) {
  core::GestureState st;
  return run(core::default_gesture_config(), st, c);
}

}  // namespace

TEST(Gestures, FiveDtNumbering) {
  EXPECT_EQ(once({1, 1, 1, 1, 1}).number, 0) << "fist";
  EXPECT_EQ(once({0, 0, 0, 0, 0}).number, 15) << "flat hand";
  EXPECT_EQ(once({1, 0, 1, 1, 1}).number, 1) << "index only: least significant bit";
  EXPECT_EQ(once({1, 1, 1, 1, 0}).number, 8) << "little only";
  EXPECT_EQ(once({1, 0, 0, 1, 1}).number, 3) << "index and middle (the 5DT 'victory')";
  EXPECT_EQ(once({0, 1, 1, 1, 1}).number, 0) << "the thumb is ignored";
  EXPECT_EQ(once({1, 0, 0.5, 0, 0}).number, core::kNoGesture) << "middle in between";
  const auto g = once({0, 0.5, 1, 0, 0});
  EXPECT_EQ(g.finger[0], core::FingerState::open);
  EXPECT_EQ(g.finger[1], core::FingerState::between);
  EXPECT_EQ(g.finger[2], core::FingerState::closed);
}

TEST(Gestures, HysteresisHoldsAStateUntilTheCurlIsClearlyPastItsThreshold) {
  const auto cfg = core::default_gesture_config();  // open <= 0.3, closed >= 0.7, h 0.05
  core::GestureState st;
  EXPECT_EQ(run(cfg, st, {0, 0.29, 0, 0, 0}).finger[1], core::FingerState::open);
  EXPECT_EQ(run(cfg, st, {0, 0.34, 0, 0, 0}).finger[1], core::FingerState::open) << "within h";
  EXPECT_EQ(run(cfg, st, {0, 0.36, 0, 0, 0}).finger[1], core::FingerState::between);
  EXPECT_EQ(run(cfg, st, {0, 0.31, 0, 0, 0}).finger[1], core::FingerState::between);
  EXPECT_EQ(run(cfg, st, {0, 0.70, 0, 0, 0}).finger[1], core::FingerState::closed);
  EXPECT_EQ(run(cfg, st, {0, 0.66, 0, 0, 0}).finger[1], core::FingerState::closed) << "within h";
  EXPECT_EQ(run(cfg, st, {0, 0.64, 0, 0, 0}).finger[1], core::FingerState::between);
  EXPECT_EQ(run(cfg, st, {0, 0.9, 0, 0, 0}).finger[1], core::FingerState::closed);
  EXPECT_EQ(run(cfg, st, {0, 0.1, 0, 0, 0}).finger[1], core::FingerState::open) << "a jump";
  // Without hysteresis a fresh state classifies by the thresholds alone.
  core::GestureState fresh;
  EXPECT_EQ(run(cfg, fresh, {0, 0.34, 0, 0, 0}).finger[1], core::FingerState::between);
}

TEST(Gestures, OpenGlovesGrabPinchTriggerAreAboveHalf) {
  using core::kGestureGrab, core::kGesturePinch, core::kGestureTrigger;
  EXPECT_EQ(once({0, 0, 0, 0, 0}).buttons, 0);
  EXPECT_EQ(once({1, 1, 1, 1, 1}).buttons, kGestureGrab | kGesturePinch | kGestureTrigger);
  // grab: mean of index..little above 0.5 (thumb not counted)
  EXPECT_EQ(once({0, 0.4, 0.6, 0.6, 0.6}).buttons & kGestureGrab, kGestureGrab);
  EXPECT_EQ(once({1, 0.4, 0.6, 0.5, 0.4}).buttons & kGestureGrab, 0);
  // pinch: mean of thumb and index above 0.5
  EXPECT_EQ(once({0.8, 0.3, 0, 0, 0}).buttons, kGesturePinch);
  // trigger: the index alone above 0.5
  EXPECT_EQ(once({0, 0.52, 0, 0, 0}).buttons, kGesturePinch * 0 + kGestureTrigger);
  EXPECT_EQ(once({0, 0.48, 0, 0, 0}).buttons, 0);
}

TEST(Gestures, CurlsRunFromTheOpenHandToTheFullCurl) {
  core::JointAngles open{}, full{};
  for (int j = 0; j < core::kJoints; ++j) {
    open[j] = core::Q16::from_int(50);
    full[j] = core::Q16::from_int(150);
  }
  core::GestureThresholds t;  // the default fingers' thresholds, no hysteresis
  t.open_below = core::default_gesture_config().open_below;
  t.closed_above = core::default_gesture_config().closed_above;
  const auto cfg = core::make_gesture_config(t, open, full);
  core::GestureState st;
  core::Gestures g;
  core::JointAngles a = open;
  a[0] = core::Q16::from_int(40);   // below the open hand: 0
  a[1] = core::Q16::from_int(100);  // half way
  a[2] = core::Q16::from_int(170);  // past full: 1
  core::detect_gestures(cfg, a, st, g);
  EXPECT_EQ(g.joint_curl[0].raw, 0);
  EXPECT_NEAR(core::to_double(g.joint_curl[1]), 0.5, 1e-5);
  EXPECT_EQ(g.joint_curl[2].raw, 65536);
  EXPECT_EQ(g.joint_curl[3].raw, 0) << "the open hand reads 0";
}

TEST(Gestures, ModelFileKeysRoundTripAndOldFilesGetDefaults) {
  const model::ModelSpec old = model::default_model();  // a file without gesture keys
  const model::GestureSpec d;
  EXPECT_FALSE(old.gestures.has_open);
  EXPECT_EQ(old.gestures.open_below, d.open_below);
  EXPECT_EQ(old.gestures.hysteresis, d.hysteresis);
  EXPECT_EQ(model::format_model(old).find("gesture"), std::string::npos)
      << "nothing new is written for a model without gesture settings";

  model::ModelSpec spec = old;
  spec.gestures.has_open = true;
  for (int j = 0; j < model::kJoints; ++j) spec.gestures.open[j] = 10 + j;
  spec.gestures.closed_above[2] = 0.8;
  spec.gestures.hysteresis = 0.1;
  spec.gestures.trigger = 0.4;
  const auto back = model::parse_model(model::format_model(spec), "t.gbm");
  EXPECT_TRUE(back.gestures.has_open);
  EXPECT_FALSE(back.gestures.has_full);
  EXPECT_EQ(back.gestures.open, spec.gestures.open);
  EXPECT_EQ(back.gestures.closed_above, spec.gestures.closed_above);
  EXPECT_EQ(back.gestures.hysteresis, 0.1);
  EXPECT_EQ(back.gestures.trigger, 0.4);
}

TEST(Gestures, BadGestureLinesAreRefusedWithTheirLine) {
  const std::string text = model::format_model(model::default_model());
  const auto with = [&](const std::string& line) {
    // insert before the checksum and fix the checksum by re-formatting: parse
    // the body alone through format_model is not possible, so rebuild by hand
    std::string body = text.substr(0, text.rfind("checksum"));
    body += line + "\n";
    const auto crc = [](const std::string& s) {
      std::uint32_t c = 0xffffffffu;
      for (unsigned char ch : s) {
        c ^= ch;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
      }
      return ~c;
    };
    char buf[48];
    std::snprintf(buf, sizeof buf, "checksum crc32 0x%08x\n", crc(body));
    return body + buf;
  };
  const int line =
      static_cast<int>(std::count(text.begin(), text.end(), '\n'));  // the new line's number
  const auto refused = [&](const std::string& l, const std::string& why) {
    try {
      model::parse_model(with(l), "m.gbm");
      ADD_FAILURE() << "accepted: " << l;
    } catch (const model::ModelFileError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(why), std::string::npos) << msg;
      (void)line;
    }
  };
  EXPECT_NO_THROW(model::parse_model(with("gesture index 0.2 0.8"), "m.gbm"));
  refused("gesture index 0.8 0.2", "OPEN_BELOW must be below CLOSED_ABOVE");
  refused("gesture thumb 0.2", "m.gbm:" + std::to_string(line) + ": expected");
  refused("gesture hysteresis 0.7", "hysteresis");
  refused("gesture wrist 0.1 0.2", "not a finger");
  refused("hand open 1 2 3", "hand open|full");
  refused("gesture opengloves 0.5 2 0.5", "0..1");
}

TEST(Gestures, DefaultModelOpenHandReadsZeroAndItsGraspsReachFullCurl) {
  const model::ModelSpec spec = model::default_model();
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  const auto frame = model::hand_frame(spec, res.model);
  const auto cfg = model::compile_gestures(spec.gestures, frame);
  core::GestureState st;
  core::Gestures g;
  core::JointAngles a{};
  for (int j = 0; j < core::kJoints; ++j)
    a[j] = core::Q16::from_raw(static_cast<std::int32_t>(std::lround(frame.open[j] * 65536)));
  core::detect_gestures(cfg, a, st, g);
  for (int f = 0; f < core::kFingers; ++f) EXPECT_EQ(g.curl[f].raw, 0) << f;
  EXPECT_EQ(g.number, 15);
  for (int j = 0; j < core::kJoints; ++j) {
    EXPECT_GE(frame.full[j] - frame.open[j], model::kMinCurlSpanDeg) << model::kJointNames[j];
    std::cout << model::kJointNames[j] << " open " << frame.open[j] << " full " << frame.full[j]
              << "\n";
  }
}

TEST(Gestures, FixedPointMatchesTheReferenceOnRecordedFrames) {
  if (!std::filesystem::is_directory(GLOVEBRIDGE_DATA_DIR))
    GTEST_SKIP() << "no recordings at " << GLOVEBRIDGE_DATA_DIR;
  const auto recs = sim::read_recordings(GLOVEBRIDGE_DATA_DIR);
  const model::ModelSpec spec = model::default_model();
  const auto res = model::compile(spec);
  ASSERT_TRUE(res.ok());
  const auto frame = model::hand_frame(spec, res.model);
  const auto cfg = model::compile_gestures(spec.gestures, frame);
  core::Estimator est(res.model);
  long frames = 0, near_threshold = 0;
  std::array<long, 17> numbers{};
  double worst = 0;
  for (const auto& rec : recs)
    for (const auto& trial : rec.trials) {
      est.reset();
      core::GestureState st;
      reference::GestureTracker ref(spec.gestures, frame);
      for (std::size_t i = 0; i < trial.joints.size(); ++i) {
        const auto s = sim::sensors_from_joints(trial.joints[i]);
        core::Output out;
        est.step(sim::counts_from_sensors(spec.calibration, s), out);
        std::array<double, model::kJoints> deg{};
        for (int j = 0; j < model::kJoints; ++j) deg[j] = core::to_double(out.angle[j]);
        core::Gestures g;
        core::detect_gestures(cfg, out.angle, st, g);
        const auto r = ref.step(deg);
        ++frames;
        for (int j = 0; j < model::kJoints; ++j) {
          const double e = std::fabs(core::to_double(g.joint_curl[j]) - r.joint_curl[j]);
          worst = std::max(worst, e);
          ASSERT_LE(e, kCurlTol) << "joint " << j;
        }
        bool states_differ = false;
        for (int f = 0; f < model::kFingers; ++f)
          states_differ |= static_cast<int>(g.finger[f]) != static_cast<int>(r.finger[f]);
        const auto& gs = spec.gestures;
        const auto near = [&](double c, double t) { return std::fabs(c - t) <= kCurlTol; };
        bool boundary = false;
        for (int f = 0; f < model::kFingers; ++f) {
          const double c = r.curl[f];
          boundary |= near(c, gs.open_below[f]) || near(c, gs.closed_above[f]) ||
                      near(c, gs.open_below[f] + gs.hysteresis) ||
                      near(c, gs.closed_above[f] - gs.hysteresis);
        }
        const auto& c = r.curl;
        boundary |= near((c[1] + c[2] + c[3] + c[4]) / 4, gs.grab) ||
                    near((c[0] + c[1]) / 2, gs.pinch) || near(c[1], gs.trigger);
        const bool buttons_differ = ((g.buttons & core::kGestureGrab) != 0) != r.grab ||
                                    ((g.buttons & core::kGesturePinch) != 0) != r.pinch ||
                                    ((g.buttons & core::kGestureTrigger) != 0) != r.trigger;
        if (states_differ || buttons_differ || g.number != r.number) {
          ASSERT_TRUE(boundary) << "frame " << frames << ": gestures differ away from a threshold";
          ++near_threshold;
          for (int f = 0; f < model::kFingers; ++f)  // carry on from the reference's state
            st.finger[f] = static_cast<core::FingerState>(static_cast<int>(r.finger[f]));
        }
        ++numbers[static_cast<std::size_t>(r.number + 1)];
      }
    }
  std::cout << "frames " << frames << ", worst curl error " << worst << ", frames differing at a "
            << "threshold " << near_threshold << "\n5DT numbers seen (-1..15):";
  for (long n : numbers) std::cout << " " << n;
  std::cout << "\n";
  EXPECT_GE(frames, 100000);
  EXPECT_LE(near_threshold, frames / 1000);
  long distinct = 0;
  for (long n : numbers) distinct += n > 0;
  EXPECT_GE(distinct, 3) << "the recordings should show more than one gesture";
}

}  // namespace glovebridge::core
