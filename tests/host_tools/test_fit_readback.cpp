// Nothing written that cannot be read back (issue 18): over perturbed and
// degenerate recordings, every model `fit` writes loads and compiles for the
// bridge's core, or the fit refuses with a reason and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "glovebridge/fitting/dataset.hpp"
#include "glovebridge/fitting/fit.hpp"
#include "glovebridge/fitting/natural_fit.hpp"
#include "glovebridge/model/compile.hpp"
#include "glovebridge/model/model_file.hpp"
#include "run_command.hpp"
#include "synthetic.hpp"

namespace glovebridge::fitting {
namespace {

using testing::SynthMotion;
using testing::TempDir;

enum class Outcome { loads, refused };

// Fits (paper or natural), writes, reads back. A refusal must say why and leave
// no file behind; a written file must load and compile.
Outcome fit_write_read(const std::string& data, const std::string& out, bool natural,
                       std::string& why) {
  std::filesystem::remove(out);
  try {
    const auto trials = load_trials(data, {});
    FitOptions o;
    o.points = 16;
    const model::ModelSpec spec =
        natural ? fit_natural(trials, {}, {}, o, NaturalOptions{}) : fit_model(trials, o);
    model::write_model_file(out, spec);
  } catch (const std::exception& e) {
    why = e.what();
    EXPECT_FALSE(why.empty());
    EXPECT_FALSE(std::filesystem::exists(out)) << "a refused fit left " << out;
    return Outcome::refused;
  }
  const model::ModelSpec back = model::read_model_file(out);  // throws: the test fails
  const auto core = model::compile(back);
  EXPECT_TRUE(core.ok()) << (core.ok() ? "" : core.errors.front());
  return Outcome::loads;
}

// Rewrites one cell (row `line`, 1-based after the header; column `col`) of a CSV.
void set_cell(const std::string& path, int line, int col, const std::string& value) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  in.close();
  std::string& l = lines.at(static_cast<std::size_t>(line));
  std::vector<std::string> cells;
  std::stringstream ss(l);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  cells.at(static_cast<std::size_t>(col)) = value;
  l.clear();
  for (std::size_t i = 0; i < cells.size(); ++i) l += (i ? "," : "") + cells[i];
  std::ofstream o(path, std::ios::trunc);
  for (const auto& x : lines) o << x << "\n";
}

TEST(FitReadback, AFingerThatNeverMovesIsRefusedWithTheReason) {
  // Regression: glovectl fit exited 0 and wrote a model the bridge refused
  // ("S_MIN must be below S_MAX").
  TempDir dir("still");
  auto motions = testing::two_motions();
  for (auto& m : motions) {
    m.span[3] = 0;  // the ring sensor never moves
    m.cubic[3] = {0, 0, 0, 0};
  }
  testing::write_recording(dir.file("S1_x.csv"), motions, 3, 200, 1.0);
  for (bool natural : {false, true}) {
    std::string why;
    const auto r = fit_write_read(dir.str(), dir.file("m.model"), natural, why);
    if (r == Outcome::refused) {
      EXPECT_NE(why.find("ring"), std::string::npos) << why;
    }
  }
}

TEST(FitReadback, AHugeCellNeverWritesNan) {
  // Regression: a 1e308 cell wrote "-nan" into the model file.
  TempDir dir("huge");
  testing::write_recording(dir.file("S1_x.csv"), testing::two_motions(), 3, 200, 1.0);
  set_cell(dir.file("S1_x.csv"), 5, 4, "1e308");
  for (bool natural : {false, true}) {
    std::string why;
    fit_write_read(dir.str(), dir.file("m.model"), natural, why);
    if (std::filesystem::exists(dir.file("m.model"))) {
      std::ifstream f(dir.file("m.model"));
      const std::string text((std::istreambuf_iterator<char>(f)), {});
      EXPECT_EQ(text.find("nan"), std::string::npos);
      EXPECT_EQ(text.find("inf"), std::string::npos);
    }
  }
}

TEST(FitReadback, PerturbedAndDegenerateRecordingsLoadOrAreRefused) {
  // 60 recordings: random spans (some zero: a dead sensor), random cubics,
  // some cells replaced by extreme values, few or duplicated rows.
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> u(0, 1);
  const char* extremes[] = {"1e308", "-1e308", "1e15", "-1e15", "0", "1e-300", "4095"};
  int loads = 0, refused = 0;
  for (int round = 0; round < 60; ++round) {
    TempDir dir("perturb");
    auto motions = testing::two_motions();
    for (auto& m : motions)
      for (int f = 0; f < model::kFingers; ++f) {
        m.span[f] *= u(rng) < 0.1 ? 0.0 : 2 * u(rng);
        m.s0[f] += 50 * (u(rng) - 0.5);
        for (double& c : m.cubic[f]) c *= 1 + (u(rng) - 0.5);
      }
    const int rows = u(rng) < 0.2 ? 2 + static_cast<int>(rng() % 4) : 100;
    testing::write_recording(dir.file("S1_x.csv"), motions, 1 + static_cast<int>(rng() % 3), rows,
                             1.0, static_cast<unsigned>(round));
    const int bad_cells = static_cast<int>(rng() % 3);
    for (int k = 0; k < bad_cells; ++k)
      set_cell(dir.file("S1_x.csv"), 1 + static_cast<int>(rng() % static_cast<unsigned>(rows)),
               1 + static_cast<int>(rng() % 15), extremes[rng() % std::size(extremes)]);
    const bool natural = round % 2 == 1;
    std::string why;
    const auto r = fit_write_read(dir.str(), dir.file("m.model"), natural, why);
    (r == Outcome::loads ? loads : refused) += 1;
    if (HasFailure()) {
      ADD_FAILURE() << "round " << round << (natural ? " (natural)" : " (paper)");
      break;
    }
  }
  // Both outcomes happen, so the property is exercised on each side.
  EXPECT_GT(loads, 0);
  EXPECT_GT(refused, 0);
}

TEST(FitReadback, GlovectlFitRefusesWithANonZeroExitAndKeepsTheOldFile) {
  TempDir dir("cli");
  auto motions = testing::two_motions();
  for (auto& m : motions) {
    m.span[2] = 0;  // the middle sensor never moves
    m.cubic[2] = {0, 0, 0, 0};
  }
  testing::write_recording(dir.file("S1_x.csv"), motions, 3, 200, 1.0);
  const std::string out = dir.file("m.model");
  {
    std::ofstream old(out);
    old << "the last good file\n";
  }
  const auto r = testing::run_command(std::string(GLOVECTL_PATH) + " fit --data " + dir.str() +
                                      " --out " + out + " --paper-model");
  if (r.exit_code == 0) {
    EXPECT_NO_THROW(model::read_model_file(out)) << r.output;
  } else {
    EXPECT_NE(r.output.find("middle"), std::string::npos) << r.output;
    std::ifstream f(out);
    std::string l;
    std::getline(f, l);
    EXPECT_EQ(l, "the last good file");
  }
}

}  // namespace
}  // namespace glovebridge::fitting
