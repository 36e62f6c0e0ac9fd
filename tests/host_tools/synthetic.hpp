#pragma once
// Synthetic joint recordings written by the tests themselves: motions whose
// joints are known functions of the simulated sensor S, so a fit has an exact
// answer to recover. Nothing here comes from the real recordings.
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "glovebridge/model/model_spec.hpp"

namespace glovebridge::testing {

using Joints = std::array<double, model::kJoints>;

// A fresh empty folder under the test temp dir, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& name) {
    path_ = std::filesystem::temp_directory_path() /
            ("glovebridge-" + name + "-" + std::to_string(::getpid()) + "-" +
             std::to_string(counter_++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string str() const { return path_.string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

inline std::string header() {
  std::string h = "t";
  for (const char* n : model::kJointNames) h += std::string(",") + n;
  return h + ",trial,motion";
}

// One synthetic motion: S_f(u) = s0[f] + span[f] * u over normalised time u;
// joint 3 (slot 0) = cubic[f] evaluated at S; joint 2 = S - joint 3 for the
// fingers; joint 1 = dip_ratio * joint 2 + dip_offset. Thumb: the sensor reads
// slots 1 + 2, so slot 1 = cubic (mcp), slot 2 = S - slot 1, slot 0 = 0.2 S + 5.
struct SynthMotion {
  std::string name;
  std::array<double, model::kFingers> s0{};
  std::array<double, model::kFingers> span{};
  std::array<std::array<double, 4>, model::kFingers> cubic{};
  double dip_ratio = 2.0 / 3.0;
  double dip_offset = 0.0;
  // Shape of u against time (1 = linear); u^shape keeps the same path in S but
  // changes the speed, so pooled and time-paired fits see different samples.
  double shape = 1.0;

  static double eval(const std::array<double, 4>& c, double s) {
    return c[0] + s * (c[1] + s * (c[2] + s * c[3]));
  }
  Joints joints_at(double u) const {
    Joints j{};
    const double ue = std::pow(u, shape);
    for (int f = 0; f < model::kFingers; ++f) {
      const double s = s0[f] + span[f] * ue;
      const double m = eval(cubic[f], s);
      if (f == 0) {
        j[0] = 0.2 * s + 5;
        j[1] = m;
        j[2] = s - m;
      } else {
        j[f * 3 + 0] = m;
        j[f * 3 + 1] = s - m;
        j[f * 3 + 2] = dip_ratio * (s - m) + dip_offset;
      }
    }
    return j;
  }
};

// Writes trials of `motions` into `path`: for every motion, `trials` repetitions
// of `rows` rows over `duration` seconds, with irregular time steps.
inline void write_recording(const std::string& path, const std::vector<SynthMotion>& motions,
                            int trials, int rows, double duration, unsigned seed = 1) {
  std::ofstream out(path);
  out << header() << "\n";
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(0.3, 1.7);
  int number = 0;  // the trial column numbers repetitions through the file
  for (const SynthMotion& m : motions)
    for (int k = 1; k <= trials; ++k) {
      std::vector<double> t{0.0};
      for (int r = 1; r < rows; ++r) t.push_back(t.back() + jitter(rng));
      const double scale = duration * (0.8 + 0.1 * k) / t.back();
      for (int r = 0; r < rows; ++r) {
        const double u = t[r] / t.back();
        const Joints j = m.joints_at(u);
        out.precision(17);
        out << t[r] * scale;
        for (double v : j) out << "," << v;
        out << "," << number + 1 << "," << m.name << "\n";
      }
      ++number;
    }
}

// Two motions far apart in S-space: "grip" closes every finger, "point" closes
// all but the index (the index stays open).
inline std::vector<SynthMotion> two_motions() {
  SynthMotion grip{"grip", {5, 10, 10, 10, 10}, {60, 150, 160, 150, 140}, {}, 2.0 / 3.0, 0.0, 1.0};
  SynthMotion point{"point", {5, 5, 10, 10, 10}, {40, 5, 150, 140, 130}, {}, 2.0 / 3.0, 0.0, 1.0};
  for (int f = 0; f < model::kFingers; ++f) {
    grip.cubic[f] = {2.0, 0.3, 0.002, -4e-6};
    point.cubic[f] = {-1.0, 0.6, -0.001, 2e-6};
  }
  return {grip, point};
}

}  // namespace glovebridge::testing
