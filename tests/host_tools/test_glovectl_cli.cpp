// glovectl as a script drives it: exit codes, JSON on stdout, errors naming
// the place, and model files written whole.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "glovebridge/model/default_model.hpp"
#include "glovebridge/model/model_file.hpp"
#include "run_command.hpp"
#include "synthetic.hpp"

namespace glovebridge {
namespace {

using testing::run_command;
using testing::TempDir;

const std::string kGlovectl = GLOVECTL_PATH;

TEST(GlovectlCli, FitThenEvalEveryMethod) {
  TempDir dir("cli");
  for (int s = 1; s <= 2; ++s)
    testing::write_recording(dir.file("S" + std::to_string(s) + "_a.csv"), testing::two_motions(),
                             2, 80, 1.0, static_cast<unsigned>(s));
  const std::string model = dir.file("m.gbm");
  auto fit = run_command(kGlovectl + " fit --data " + dir.str() + " --out " + model +
                         " --points 12 --pairing time --json");
  ASSERT_EQ(fit.exit_code, 0) << fit.output;
  const auto summary = nlohmann::json::parse(fit.output);
  EXPECT_EQ(summary["trials"], 8);
  const model::ModelSpec spec = model::read_model_file(model);
  ASSERT_EQ(spec.motions.size(), 2u);
  EXPECT_EQ(spec.motions[0].trajectory.size(), 12u);
  EXPECT_NE(spec.provenance.find("--pairing time"), std::string::npos) << spec.provenance;

  for (const char* method :
       {"equal-split", "baseline", "linear", "paper", "paper-points", "default"}) {
    auto r = run_command(kGlovectl + " eval --model " + model + " --data " + dir.str() +
                         " --method " + method + " --json");
    ASSERT_EQ(r.exit_code, 0) << method << ": " << r.output;
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j["method"], method);
    EXPECT_TRUE(j["overall_rms_deg"].is_number()) << method;
    EXPECT_EQ(j["joint_rms_deg"].size(), 15u);
    EXPECT_EQ(j["group_rms_deg"].size(), 4u);
    EXPECT_TRUE(j["motion_rms_deg"].contains("grip"));
    const bool mixes =
        std::string(method).rfind("paper", 0) == 0 || std::string(method) == "default";
    EXPECT_EQ(j["dominant_motion_accuracy"].is_number(), mixes) << method;
  }
  auto cv = run_command(kGlovectl + " eval --data " + dir.str() +
                        " --method paper --cross-validate subject --noise 2 --reference --json");
  ASSERT_EQ(cv.exit_code, 0) << cv.output;
  const auto j = nlohmann::json::parse(cv.output);
  EXPECT_EQ(j["folds"].size(), 2u);
  EXPECT_EQ(j["engine"], "reference");
  EXPECT_EQ(j["noise_deg"], 2.0);

  auto text = run_command(kGlovectl + " eval --model " + model + " --data " + dir.str());
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("overall        RMS"), std::string::npos) << text.output;
}

TEST(GlovectlCli, CrossLabFitsOnOneFolderAndScoresAnother) {
  TempDir fit_dir("clilaba"), test_dir("clilabb");
  for (int s = 1; s <= 2; ++s)
    testing::write_recording(fit_dir.file("S" + std::to_string(s) + "_a.csv"),
                             testing::two_motions(), 2, 80, 1.0, static_cast<unsigned>(s));
  testing::write_recording(test_dir.file("01_grasp-su07.csv"), testing::two_motions(), 2, 80, 1.0,
                           7u);
  const std::string model = fit_dir.file("m.gbm");
  ASSERT_EQ(run_command(kGlovectl + " fit --data " + fit_dir.str() + " --out " + model).exit_code,
            0);
  for (const char* method : {"equal-split", "linear", "paper", "default"}) {
    auto cross = run_command(kGlovectl + " eval --fit-data " + fit_dir.str() + " --data " +
                             test_dir.str() + " --method " + method + " --json");
    ASSERT_EQ(cross.exit_code, 0) << method << ": " << cross.output;
    const auto j = nlohmann::json::parse(cross.output);
    EXPECT_EQ(j["protocol"], "fitted on " + fit_dir.str());
    EXPECT_TRUE(j["rms14_deg"].is_number()) << method;
    if (std::string(method) == "linear") continue;  // --model would fit linear in-sample
    // The same as fitting with `glovectl fit` and scoring that file: near, not
    // equal, because eval fits its smoothing for its own frame rate (100 Hz)
    // where the file has the glove's 75 Hz (measured 0.004 degrees apart).
    auto given = run_command(kGlovectl + " eval --model " + model + " --data " + test_dir.str() +
                             " --method " + method + " --json");
    ASSERT_EQ(given.exit_code, 0) << given.output;
    EXPECT_NEAR(j["overall_rms_deg"].get<double>(),
                nlohmann::json::parse(given.output)["overall_rms_deg"].get<double>(), 0.05)
        << method;
  }
  auto cal = run_command(kGlovectl + " eval --fit-data " + fit_dir.str() + " --data " +
                         test_dir.str() + " --method default --user-range 1 --json");
  ASSERT_EQ(cal.exit_code, 0) << cal.output;
  EXPECT_EQ(nlohmann::json::parse(cal.output)["user_range_seconds"], 1.0);
  auto bad = run_command(kGlovectl + " eval --fit-data " + fit_dir.str() + " --data " +
                         test_dir.str() + " --cross-validate subject");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("--fit-data fits every model itself"), std::string::npos) << bad.output;
  bad = run_command(kGlovectl + " eval --model " + model + " --data " + test_dir.str() +
                    " --user-range 1");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("--user-range needs"), std::string::npos) << bad.output;
}

TEST(GlovectlCli, LeaveOneSourceOutFitsOnTheOthersTogether) {
  // Two sources given apart score as the one folder holding both: --fit-data
  // repeated fits on every source's trials together.
  TempDir a("clisrca"), b("clisrcb"), both("clisrcab"), test("clisrct");
  for (int s = 1; s <= 2; ++s) {
    const std::string name = "S" + std::to_string(s) + "_a.csv";
    testing::write_recording((s == 1 ? a : b).file(name), testing::two_motions(), 2, 80, 1.0,
                             static_cast<unsigned>(s));
    testing::write_recording(both.file(name), testing::two_motions(), 2, 80, 1.0,
                             static_cast<unsigned>(s));
  }
  testing::write_recording(test.file("S9_a.csv"), testing::two_motions(), 2, 80, 1.0, 9u);
  for (const char* method : {"linear", "paper", "default"}) {
    const std::string tail = " --data " + test.str() + " --method " + method + " --json";
    const auto apart =
        run_command(kGlovectl + " eval --fit-data " + a.str() + " --fit-data " + b.str() + tail);
    const auto together = run_command(kGlovectl + " eval --fit-data " + both.str() + tail);
    ASSERT_EQ(apart.exit_code, 0) << apart.output;
    ASSERT_EQ(together.exit_code, 0) << together.output;
    auto j = nlohmann::json::parse(apart.output), k = nlohmann::json::parse(together.output);
    EXPECT_EQ(j["protocol"], "fitted on " + a.str() + " + " + b.str());
    EXPECT_EQ(j["fit_data"].size(), 2u);
    for (const char* key : {"overall_rms_deg", "rms14_deg", "joint_rms_deg"})
      EXPECT_EQ(j[key], k[key]) << method << " " << key;
  }
}

TEST(GlovectlCli, BadDataIsRefusedWithItsPlace) {
  TempDir dir("clibad");
  testing::write_recording(dir.file("S1_a.csv"), testing::two_motions(), 1, 10, 1.0);
  // Spoil the index PIP of the third data row (line 4).
  std::ifstream in(dir.file("S1_a.csv"));
  std::string text, line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 4) {
      std::size_t pos = 0;
      for (int c = 0; c < 5; ++c) pos = line.find(',', pos) + 1;  // column 6 = index_pip
      line = line.substr(0, pos) + "x1" + line.substr(line.find(',', pos));
    }
    text += line + "\n";
  }
  std::ofstream(dir.file("S1_a.csv")) << text;
  auto r = run_command(kGlovectl + " fit --data " + dir.str() + " --out " + dir.file("m.gbm"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("S1_a.csv:4: column index_pip"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("m.gbm")));

  std::ofstream(dir.file("S1_a.csv")) << "t,thumb_cmc\n0,1\n";
  r = run_command(kGlovectl + " eval --data " + dir.str() + " --method linear --json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("S1_a.csv:1: column thumb_mcp: missing column"), std::string::npos)
      << r.output;

  std::ofstream(dir.file("S1_a.csv")) << testing::header() << "\n";
  r = run_command(kGlovectl + " eval --data " + dir.str() + " --method linear");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no data rows"), std::string::npos) << r.output;

  r = run_command(kGlovectl + " eval --data " + dir.str() + " --method nonsense");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.exit_code, 1);  // a usage error, not a data error
}

// One cell of a recording replaced: data row `row` (1 = the first after the
// header), column `column` (0 = t). A blank line before the row, which the
// reader skips, makes the row's line one more than its number + 1.
std::string with_cell(const std::string& path, int row, int column, const std::string& value) {
  std::ifstream in(path);
  std::string text, line;
  for (int n = 0; std::getline(in, line); ++n) {
    if (n == row) {
      std::size_t pos = 0;
      for (int c = 0; c < column; ++c) pos = line.find(',', pos) + 1;
      line = "\n" + line.substr(0, pos) + value + line.substr(line.find(',', pos));
    }
    text += line + "\n";
  }
  return text;
}

TEST(GlovectlCli, AbsurdJointAnglesAreRefusedWithTheirPlace) {
  TempDir dir("cliabsurd");
  const std::string csv = dir.file("S1_a.csv");
  const auto fit_with = [&](const char* value) {
    testing::write_recording(csv, testing::two_motions(), 2, 10, 1.0);
    const std::string text = with_cell(csv, 15, 5, value);  // row 15's index_pip
    std::ofstream(csv) << text;
    return run_command(kGlovectl + " fit --data " + dir.str() + " --out " + dir.file("m.gbm"));
  };
  for (const char* value : {"1e8", "1e308", "-180.5"}) {
    const auto r = fit_with(value);
    EXPECT_EQ(r.exit_code, 1) << value;
    // Row 15 is line 17: the header, then the blank line before it.
    EXPECT_NE(r.output.find("S1_a.csv:17: column index_pip: "), std::string::npos)
        << value << ": " << r.output;
    EXPECT_NE(r.output.find("plausible: -180 to 180"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("m.gbm"))) << value;
  }
  // The range's ends are angles.
  const auto r = fit_with("-180");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(GlovectlCli, EvalWithoutAModelScoresTheShippedOne) {
  TempDir dir("clishipped");
  for (int s = 1; s <= 2; ++s)
    testing::write_recording(dir.file("S" + std::to_string(s) + "_a.csv"), testing::two_motions(),
                             2, 80, 1.0, static_cast<unsigned>(s));
  const std::string shipped = dir.file("shipped.gbm");
  std::ofstream(shipped) << model::default_model_text();
  const std::string eval = kGlovectl + " eval --method default --json --data " + dir.str();
  const auto implicit = run_command(eval);
  const auto given = run_command(eval + " --model " + shipped);
  ASSERT_EQ(implicit.exit_code, 0) << implicit.output;
  ASSERT_EQ(given.exit_code, 0) << given.output;
  auto a = nlohmann::json::parse(implicit.output), b = nlohmann::json::parse(given.output);
  EXPECT_EQ(a["protocol"], "shipped model");
  EXPECT_EQ(b["protocol"], "model");
  a.erase("protocol");
  b.erase("protocol");
  EXPECT_EQ(a, b);  // every figure the same
}

TEST(GlovectlCli, CalibrateReplacesOnlyTheCalibration) {
  TempDir dir("clical");
  testing::write_recording(dir.file("S1_a.csv"), testing::two_motions(), 2, 60, 1.0);
  const std::string model = dir.file("m.gbm");
  ASSERT_EQ(run_command(kGlovectl + " fit --data " + dir.str() + " --out " + model).exit_code, 0);
  const model::ModelSpec before = model::read_model_file(model);
  std::ofstream(dir.file("r.csv")) << "mcp_deg,thumb,index,middle,ring,little\n"
                                      "0,200,300,250,400,100\n30,500,700,550,800,400\n"
                                      "60,800,1100,850,1200,700\n90,1100,1500,1150,1600,1000\n";
  auto r = run_command(kGlovectl + " calibrate --readings " + dir.file("r.csv") + " --model " +
                       model + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_NEAR(j["fingers"]["index"]["gain_deg_per_count"].get<double>(), 30.0 / 400, 1e-9);
  const model::ModelSpec after = model::read_model_file(model);
  EXPECT_NEAR(after.calibration.gain[0], 0.1, 1e-12);
  EXPECT_NEAR(after.calibration.offset[0], -20, 1e-9);
  EXPECT_NEAR(after.calibration.offset[1], -22.5, 1e-9);
  EXPECT_EQ(model::format_model([&] {
              auto s = after;
              s.calibration = before.calibration;
              return s;
            }()),
            model::format_model(before));
  // No temporary left beside the model.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.str())) files += e.is_regular_file();
  EXPECT_EQ(files, 3);

  std::ofstream(dir.file("bad.csv")) << "mcp_deg,thumb,index,middle,ring,little\n0,1,2,3,4\n";
  r = run_command(kGlovectl + " calibrate --readings " + dir.file("bad.csv") + " --model " + model);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("bad.csv:2:"), std::string::npos) << r.output;
  EXPECT_EQ(model::format_model(model::read_model_file(model)), model::format_model(after));
}

TEST(GlovectlCli, UserCalibrationFromACapture) {
  TempDir dir("capcli");
  testing::write_recording(dir.file("S1_a.csv"), testing::two_motions(), 2, 60, 1.0, 3);
  const std::string model = dir.file("m.gbm");
  const auto plain = model::read_model_file(
      (run_command(kGlovectl + " fit --data " + dir.str() + " --out " + model), model));
  const std::string motion = plain.motions[0].name;
  const std::string cap = dir.file("grip.jsonl");
  {
    std::ofstream out(cap);
    out << R"({"event":"start","source":"test"})"
        << "\n";
    for (int k = 0; k <= 10; ++k)
      out << R"({"event":"frame","n":)" << k << R"(,"t_us":)" << k * 13333 << R"(,"counts":[)"
          << 1000 + 100 * k << ",1000,1000,1000," << 1000 + 50 * k << "]}\n";
  }
  auto r = run_command(kGlovectl + " fit --data " + dir.str() + " --out " + model +
                       " --points 11 --calibration-capture " + motion + "=" + cap);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto spec = model::read_model_file(model);
  EXPECT_NEAR(spec.motions[0].trajectory.back()[0], 0.1 * 2000 - 100, 1e-9);
  EXPECT_NEAR(spec.motions[0].trajectory.back()[4], 0.1 * 1500 - 100, 1e-9);
  EXPECT_NE(spec.provenance.find("capture " + motion + "="), std::string::npos);
  std::ofstream(cap, std::ios::app) << "{broken\n";
  r = run_command(kGlovectl + " fit --data " + dir.str() + " --out " + model +
                  " --calibration-capture " + motion + "=" + cap);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("grip.jsonl:13: not a JSON object"), std::string::npos) << r.output;
  // The model file from before is untouched by the refused fit.
  EXPECT_EQ(model::read_model_file(model).motions[0].trajectory, spec.motions[0].trajectory);
}

}  // namespace
}  // namespace glovebridge
