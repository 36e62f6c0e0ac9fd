#include <gtest/gtest.h>

#include <fstream>

#include "glovebridge/fitting/calibration.hpp"
#include "synthetic.hpp"

namespace glovebridge::fitting {
namespace {

using testing::TempDir;

std::string write(const TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.file(name);
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    read_calibration_readings(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Calibration, RecoversEq4FromReadingsAtFourAngles) {
  // A glove whose finger f reads counts = (angle - offset_f) / gain_f, plus a
  // little ADC noise; two readings per angle.
  const double gain[5] = {0.08, 0.075, 0.09, 0.07, 0.1};
  const double offset[5] = {-20, -35, -10, -50, -5};
  std::string csv = "mcp_deg,thumb,index,middle,ring,little,note\n";
  const double wobble[2] = {-0.4, 0.4};
  for (int a : {0, 30, 60, 90})
    for (double w : wobble) {
      csv += std::to_string(a);
      for (int f = 0; f < 5; ++f) csv += "," + std::to_string((a - offset[f]) / gain[f] + w);
      csv += ",pose\n";
    }
  TempDir dir("cal");
  const auto readings = read_calibration_readings(write(dir, "r.csv", csv));
  ASSERT_EQ(readings.size(), 8u);
  EXPECT_EQ(readings[0].line, 2);
  const CalibrationFit fit = fit_calibration(readings);
  EXPECT_EQ(fit.angles, (std::vector<double>{0, 30, 60, 90}));
  for (int f = 0; f < 5; ++f) {
    // The wobble is symmetric at every angle, so the line is the generating
    // one up to the attenuation noise in x causes (0.16 / var(counts) ~ 1.5e-6).
    EXPECT_NEAR(fit.calibration.gain[f], gain[f], 1e-5 * gain[f]) << f;
    EXPECT_NEAR(fit.calibration.offset[f], offset[f], 1e-3) << f;
    // The +-0.4 count wobble is 0.4 * gain degrees off the line.
    EXPECT_NEAR(fit.residual_rms_deg[f], 0.4 * gain[f], 1e-3 * gain[f]) << f;
  }
}

TEST(Calibration, BadInputNamesFileLineAndColumn) {
  TempDir dir("calbad");
  const std::string hdr = "mcp_deg,thumb,index,middle,ring,little\n";
  EXPECT_EQ(error_of(write(dir, "nan.csv", hdr + "0,1,2,3,4,5\n30, 7,abc,3,4,5\n")),
            dir.file("nan.csv") + ":3:7: column `index`: 'abc' is not a number");
  EXPECT_EQ(error_of(write(dir, "empty_cell.csv", hdr + "0,1,2,3,,5\n")),
            dir.file("empty_cell.csv") + ":2:9: column `ring`: '' is not a number");
  EXPECT_NE(error_of(write(dir, "nocol.csv", "mcp_deg,thumb,index,middle,ring\n0,1,2,3,4\n"))
                .find("nocol.csv:1:1: header has no `little` column"),
            std::string::npos);
  EXPECT_NE(error_of(write(dir, "short.csv", hdr + "0,1,2,3,4\n")).find("short.csv:2:"),
            std::string::npos);
  EXPECT_NE(error_of(write(dir, "norows.csv", hdr)).find("norows.csv:2:1: no readings"),
            std::string::npos);
  EXPECT_NE(error_of(write(dir, "blank.csv", "")).find("blank.csv:1:1: empty file"),
            std::string::npos);
  EXPECT_NE(error_of(dir.file("missing.csv")).find("cannot open"), std::string::npos);
}

TEST(Calibration, RefusesWhatCannotDetermineALine) {
  CalibrationReading r;
  r.counts = {100, 200, 300, 400, 500};
  EXPECT_THROW(fit_calibration({r, r}), std::invalid_argument);  // one angle only
  CalibrationReading r2 = r;
  r2.mcp_deg = 90;
  r2.counts = {900, 200, 1300, 1400, 1500};  // index does not change: dead sensor
  try {
    fit_calibration({r, r2});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("index"), std::string::npos) << e.what();
  }
  // The board's calibration rule, now shared (model::fit_eq4): a sensor that
  // moved under 20 counts is refused, not fitted with a gain of degrees per noise.
  r2.counts = {900, 219, 1300, 1400, 1500};
  try {
    fit_calibration({r, r2});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "index: the sensor moved only 19 counts over the poses; is it connected and on "
              "the finger?");
  }
  r2.counts[1] = 220;
  EXPECT_NO_THROW(fit_calibration({r, r2}));
}

}  // namespace
}  // namespace glovebridge::fitting
