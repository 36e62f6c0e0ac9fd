#include <gtest/gtest.h>

#include <random>

#include "glovebridge/fitting/least_squares.hpp"

namespace glovebridge::fitting {
namespace {

TEST(FitCubic, RecoversCoefficientsAtSensorScale) {
  // S in the glove's range (tens to hundreds of degrees): raw monomials would
  // span 7 decades; the fit must still return the generating coefficients.
  const std::array<double, 4> c{-12.5, 0.42, 0.0031, -7.5e-6};
  std::vector<double> x, y;
  for (int i = 0; i <= 200; ++i) {
    const double s = 20.0 + i;
    x.push_back(s);
    y.push_back(c[0] + c[1] * s + c[2] * s * s + c[3] * s * s * s);
  }
  const auto got = fit_cubic(x, y);
  EXPECT_NEAR(got[0], c[0], 1e-7);
  EXPECT_NEAR(got[1], c[1], 1e-9);
  EXPECT_NEAR(got[2], c[2], 1e-11);
  EXPECT_NEAR(got[3], c[3], 1e-13);
}

TEST(FitCubic, IsTheLeastSquaresSolutionUnderNoise) {
  // Residuals of a least-squares fit are orthogonal to every basis column.
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 2);
  std::vector<double> x, y;
  for (int i = 0; i < 500; ++i) {
    const double s = -50.0 + 0.5 * i;
    x.push_back(s);
    y.push_back(0.5 * s + 3 + noise(rng));
  }
  const auto c = fit_cubic(x, y);
  for (int k = 0; k < 4; ++k) {
    double dot = 0, norm = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double r = y[i] - (c[0] + c[1] * x[i] + c[2] * x[i] * x[i] + c[3] * x[i] * x[i] * x[i]);
      dot += r * std::pow(x[i], k);
      norm += std::pow(x[i], 2 * k);
    }
    EXPECT_LT(std::abs(dot) / std::sqrt(norm), 1e-6) << "basis column " << k;
  }
}

TEST(FitCubic, FallsBackToWhatThePointsDetermine) {
  const auto two = fit_cubic({10, 10, 20}, {1, 1, 3});  // two distinct x: a line
  EXPECT_NEAR(two[0], -1, 1e-9);
  EXPECT_NEAR(two[1], 0.2, 1e-9);
  EXPECT_EQ(two[2], 0);
  EXPECT_EQ(two[3], 0);
  const auto one = fit_cubic({7, 7}, {4, 6});  // one distinct x: the mean
  EXPECT_NEAR(one[0], 5, 1e-12);
  EXPECT_EQ(one[1], 0);
  EXPECT_THROW(fit_cubic({}, {}), std::invalid_argument);
  EXPECT_THROW(fit_cubic({1, 2}, {1}), std::invalid_argument);
}

TEST(FitLine, SlopeInterceptAndConstantInput) {
  const auto l = fit_line({0, 30, 60, 90}, {100, 400, 700, 1000});
  EXPECT_NEAR(l[0], 100, 1e-9);
  EXPECT_NEAR(l[1], 10, 1e-12);
  const auto flat = fit_line({5, 5, 5}, {1, 2, 3});
  EXPECT_NEAR(flat[0], 2, 1e-12);
  EXPECT_EQ(flat[1], 0);
}

TEST(SolveLeastSquares, MultiOutput) {
  Eigen::MatrixXd a(4, 2);
  a << 1, 0, 1, 1, 1, 2, 1, 3;
  Eigen::MatrixXd b(4, 2);
  b << 1, 0, 3, -1, 5, -2, 7, -3;  // y1 = 1 + 2x, y2 = -x
  const Eigen::MatrixXd x = solve_least_squares(a, b);
  EXPECT_NEAR(x(0, 0), 1, 1e-12);
  EXPECT_NEAR(x(1, 0), 2, 1e-12);
  EXPECT_NEAR(x(0, 1), 0, 1e-12);
  EXPECT_NEAR(x(1, 1), -1, 1e-12);
  EXPECT_THROW(solve_least_squares(a, Eigen::MatrixXd(3, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace glovebridge::fitting
