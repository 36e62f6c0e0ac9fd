// The BVH reader: its errors name the line, each skeleton's flexion is the
// joint's own rotation about its flexion axis (a synthetic ManipNet hand, and
// its mirror image), what `glovectl record --bvh` writes reads back as the
// angles recorded, and on the real ManipNet recordings the PIP joints agree
// with the approximate CSVs beside them (the joints where both conversions
// measure the same angle).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include "glovebridge/fitting/bvh.hpp"
#include "glovebridge/fitting/dataset.hpp"
#include "recording_writer.hpp"
#include "run_command.hpp"
#include "synthetic.hpp"

namespace glovebridge::fitting {
namespace {

using glovebridge::testing::TempDir;

std::string write(const TempDir& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir.file(name)) << text;
  return dir.file(name);
}

std::string refusal(const std::string& path) {
  try {
    read_bvh_recording(path);
  } catch (const sim::RecordingError& e) {
    return e.what();
  }
  return "(read without an error)";
}

TEST(Bvh, MalformedFilesAreRefusedWithTheirLine) {
  TempDir dir("bvhbad");
  const std::string head =
      "HIERARCHY\nROOT hand\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xrotation Yrotation Zrotation\n}\n";
  EXPECT_EQ(refusal(write(dir, "a.bvh", head + "MOTION\nFrames: 2\nFrame Time: 0.01\n0 0 0\n")),
            dir.file("a.bvh") + ":10: Frames: 2, but 1 frame lines");
  EXPECT_EQ(refusal(write(dir, "b.bvh", head + "MOTION\nFrames: 1\nFrame Time: 0.01\n0 x 0\n")),
            dir.file("b.bvh") + ":10: 'x' is not a number");
  EXPECT_EQ(refusal(write(dir, "c.bvh", head + "MOTION\nFrames: 1\nFrame Time: 0.01\n0 0\n")),
            dir.file("c.bvh") + ":10: 2 values, the hierarchy has 3 channels");
  EXPECT_EQ(refusal(write(dir, "d.bvh", "HIERARCHY\nROOT hand\n{\n  CHANNELS 1 Wrotation\n")),
            dir.file("d.bvh") + ":4: unknown channel 'Wrotation'");
  EXPECT_EQ(refusal(write(dir, "e.bvh", "MOTION\n")), dir.file("e.bvh") + ":1: expected HIERARCHY");
  // Well formed, but no hand this reader knows.
  const std::string other = refusal(write(dir, "f.bvh",
                                          head + "MOTION\nFrames: 1\nFrame Time: "
                                                 "0.01\n0 0 0\n"));
  EXPECT_NE(other.find("f.bvh: not a hand skeleton this reader knows"), std::string::npos) << other;
}

// A hand with ManipNet's joint names: each finger's bones along -X from the
// wrist (fanning out along Z); every *_FE joint turns about Z, the thumb's
// after a fixed pre-rotation about X (which keeps -X along the bone), the MCPs
// about Z and Y (flexion and abduction). `mirror`: the left hand, X offsets and Y/Z rotations
// negated.
struct ManipNetHand {
  bool mirror = false;
  std::string text(const std::vector<std::array<double, 3>>& finger_frames) const {
    const double m = mirror ? -1 : 1;
    auto off = [&](double x, double y, double z = 0) {
      return "OFFSET " + std::to_string(m * x) + " " + std::to_string(y) + " " + std::to_string(z) +
             "\n";
    };
    std::string s = "HIERARCHY\nROOT WRIST\n{\n" + off(0, 0) +
                    "CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation\n";
    const char* fingers[] = {"INDEX", "MIDDLE", "RING", "PINKY"};
    s += "JOINT THUMB_CMC_FE\n{\n" + off(-0.3, 0.5) + "CHANNELS 3 Yrotation Xrotation Zrotation\n";
    s += "JOINT THUMB_CMC_AA\n{\n" + off(-0.3, 0) + "CHANNELS 3 Yrotation Xrotation Zrotation\n";
    s += "JOINT THUMB_MCP_FE\n{\n" + off(-0.3, 0) + "CHANNELS 3 Yrotation Xrotation Zrotation\n";
    s += "JOINT THUMB_IP_FE\n{\n" + off(-0.3, 0) + "CHANNELS 3 Yrotation Xrotation Zrotation\n";
    s += "End Site\n{\nOFFSET 0 0 0\n}\n}\n}\n}\n}\n";
    for (int f = 0; f < 4; ++f) {
      const std::string n = fingers[f];
      // The fingers fan out across the palm, along the flexion axis (Z).
      s += "JOINT " + n + "_MCP\n{\n" + off(-1, 0, 0.2 * f) +
           "CHANNELS 3 Yrotation Xrotation Zrotation\n";
      s += "JOINT " + n + "_PIP_FE\n{\n" + off(-0.4, 0) +
           "CHANNELS 3 Yrotation Xrotation Zrotation\n";
      s += "JOINT " + n + "_DIP_FE\n{\n" + off(-0.3, 0) +
           "CHANNELS 3 Yrotation Xrotation Zrotation\n";
      s += "End Site\n{\nOFFSET 0 0 0\n}\n}\n}\n}\n";
    }
    s += "}\nMOTION\nFrames: " + std::to_string(finger_frames.size()) + "\nFrame Time: 0.01\n";
    for (const auto& v : finger_frames) {  // mcp flexion, mcp abduction, pip = dip flexion
      const double mcp = v[0], abd = v[1], fe = v[2];
      s += "0 0 0 0 0 0";
      for (int k = 0; k < 4; ++k)  // thumb: pre-rotation about X, flexion about Z
        s += " 0 " + std::to_string(25.0) + " " + std::to_string(m * fe);
      for (int f = 0; f < 4; ++f) {
        s += " " + std::to_string(m * abd) + " 0 " + std::to_string(m * mcp);
        // A finger's hinges stay parallel to its MCP's flexion axis (Z).
        for (int k = 0; k < 2; ++k) s += " 0 0 " + std::to_string(m * fe);
      }
      s += "\n";
    }
    return s;
  }
};

TEST(Bvh, ManipNetFlexionIsEachJointsOwnRotationSignedAndMirrored) {
  TempDir dir("bvhmanip");
  const std::vector<std::array<double, 3>> frames = {
      {0, 0, 0}, {30, 0, 45}, {-20, 0, -5}, {60, 15, 90}, {10, -20, 20}};
  for (bool mirror : {false, true}) {
    const std::string text = ManipNetHand{mirror}.text(frames);
    const std::string path = write(dir, mirror ? "left.bvh" : "right.bvh", text);
    const auto before_frames = text.substr(0, text.find("Frame Time"));
    const int frame_line =
        2 + static_cast<int>(std::count(before_frames.begin(), before_frames.end(), '\n'));
    const sim::Recording rec = read_bvh_recording(path);
    ASSERT_EQ(rec.trials.size(), 1u);
    const sim::Trial& t = rec.trials.front();
    ASSERT_EQ(t.joints.size(), frames.size());
    EXPECT_DOUBLE_EQ(t.t[3], 0.03);
    EXPECT_EQ(t.first_line, frame_line);
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const auto& j = t.joints[k];
      for (int slot : {1, 2}) EXPECT_NEAR(j[slot], frames[k][2], 1e-4) << k;  // thumb MCP, IP
      for (int f = 1; f < 5; ++f) {
        // Flexion alone: the abduction (about the Y axis, before flexion) is
        // not counted, whichever hand.
        EXPECT_NEAR(j[3 * f], frames[k][0], 1e-4) << "mcp " << f << " frame " << k << " " << mirror;
        EXPECT_NEAR(j[3 * f + 1], frames[k][2], 1e-4) << "pip " << f << " frame " << k;
        EXPECT_NEAR(j[3 * f + 2], frames[k][2], 1e-4) << "dip " << f << " frame " << k;
      }
    }
  }
}

TEST(Bvh, WhatGlovectlRecordWritesReadsBackAsRecorded) {
  TempDir dir("bvhtrip");
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> angle(-30.0f, 120.0f);
  std::vector<glovectl::RecordedFrame> frames(200);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    frames[k].t = static_cast<double>(k) / 75.0;
    for (auto& a : frames[k].angle_deg) a = angle(rng);
  }
  const std::string path = write(dir, "rec.bvh", glovectl::bvh_text(frames, 75.0));
  const auto trials = load_trials(path, {});
  ASSERT_EQ(trials.size(), 1u);
  ASSERT_EQ(trials[0].joints.size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_NEAR(trials[0].t[k], frames[k].t, 1e-6);  // the frame time has 9 decimals
    for (int j = 0; j < model::kJoints; ++j)
      EXPECT_NEAR(trials[0].joints[k][j], frames[k].angle_deg[j], 5.1e-5) << k << " " << j;
  }
  // glovectl convert writes those angles as the joint CSV format, which reads
  // back the same (both with 4 decimals).
  const auto r = glovebridge::testing::run_command(std::string(GLOVECTL_PATH) + " convert " + path +
                                                   " --out " + dir.file("rec.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto csv = load_trials(dir.file("rec.csv"), {});
  ASSERT_EQ(csv.size(), 1u);
  for (std::size_t k = 0; k < frames.size(); ++k)
    for (int j = 0; j < model::kJoints; ++j)
      EXPECT_NEAR(csv[0].joints[k][j], trials[0].joints[k][j], 5.1e-5) << k << " " << j;
}

const std::string kMocap = std::string(GLOVEBRIDGE_SHARED_DATA) + "/manipnet-mocap";

TEST(Bvh, ManipNetPipAgreesWithTheApproximateCsvs) {
  if (!std::filesystem::is_directory(kMocap + "/source")) GTEST_SKIP() << "no " << kMocap;
  // Where both conversions measure one angle: a hinge whose bones both have
  // length, bent one way. The CSV's unsigned angle between bone vectors is
  // then the reader's signed one (docs/FITTING.md has every joint).
  for (const char* name : {"cup1_rightHand", "cup1_leftHand"}) {
    const auto bvh = load_trials(kMocap + "/source/" + name + ".bvh", {});
    const auto csv = load_trials(kMocap + "/" + name + ".csv", {});
    ASSERT_EQ(bvh.size(), 1u);
    ASSERT_EQ(bvh[0].joints.size(), csv[0].joints.size());
    for (int j : {4, 7, 10, 13}) {  // the four PIPs
      double sq = 0, mean = 0;
      for (std::size_t k = 0; k < bvh[0].joints.size(); ++k) {
        const double d = bvh[0].joints[k][j] - csv[0].joints[k][j];
        sq += d * d;
        mean += bvh[0].joints[k][j];
      }
      const double n = static_cast<double>(bvh[0].joints.size());
      EXPECT_LT(std::sqrt(sq / n), 4.0) << name << " " << model::kJointNames[j];
      EXPECT_GT(mean / n, 10.0) << name << " " << model::kJointNames[j] << ": flexion positive";
    }
  }
}

}  // namespace
}  // namespace glovebridge::fitting
