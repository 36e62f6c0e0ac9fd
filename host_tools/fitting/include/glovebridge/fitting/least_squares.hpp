#pragma once
// Least-squares fits, all solved by Eigen (column-pivoting Householder QR).
#include <Eigen/Dense>
#include <array>
#include <vector>

namespace glovebridge::fitting {

// Coefficients c0..c3 of y = c0 + c1 x + c2 x^2 + c3 x^3. x is scaled to
// [-1, 1] before solving so the normal matrix stays well conditioned at
// S ~ 200 degrees. With fewer than 4 distinct x the fit falls back to the
// highest degree the points determine. Throws std::invalid_argument when empty.
std::array<double, 4> fit_cubic(const std::vector<double>& x, const std::vector<double>& y);

// {c0, c1} of y = c0 + c1 x; a constant x gives {mean(y), 0}.
std::array<double, 2> fit_line(const std::vector<double>& x, const std::vector<double>& y);

// X minimising ||A X - B|| (Frobenius).
Eigen::MatrixXd solve_least_squares(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace glovebridge::fitting
