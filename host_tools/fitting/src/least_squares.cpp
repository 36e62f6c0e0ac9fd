#include "glovebridge/fitting/least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace glovebridge::fitting {

Eigen::MatrixXd solve_least_squares(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows()) throw std::invalid_argument("least squares: row counts differ");
  if (a.rows() == 0) throw std::invalid_argument("least squares: no samples");
  return a.colPivHouseholderQr().solve(b);
}

std::array<double, 4> fit_cubic(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("cubic fit: x and y differ in length");
  if (x.empty()) throw std::invalid_argument("cubic fit: no samples");
  // Scale and centre x into [-1, 1]: monomials of S ~ 200 span 7 decades otherwise.
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  const double centre = 0.5 * (*lo + *hi);
  const double half = 0.5 * (*hi - *lo);
  const double scale = half > 0 ? half : 1.0;
  // The points determine at most (distinct x - 1) as the degree.
  std::set<double> distinct(x.begin(), x.end());
  const int degree = static_cast<int>(std::min<std::size_t>(3, distinct.size() - 1));
  const auto n = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd a(n, degree + 1);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = (x[static_cast<std::size_t>(i)] - centre) / scale;
    double p = 1.0;
    for (int k = 0; k <= degree; ++k, p *= u) a(i, k) = p;
    b(i) = y[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXd q = solve_least_squares(a, b);
  // Back to powers of x: sum_k q_k ((x - centre) / scale)^k, expanded binomially.
  std::array<double, 4> c{};
  for (int k = 0; k <= degree; ++k) {
    const double qk = q(k) / std::pow(scale, k);
    double binom = 1.0;  // C(k, m)
    for (int m = 0; m <= k; ++m) {
      c[static_cast<std::size_t>(m)] += qk * binom * std::pow(-centre, k - m);
      binom = binom * (k - m) / (m + 1);
    }
  }
  return c;
}

std::array<double, 2> fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("line fit: x and y differ in length");
  if (x.empty()) throw std::invalid_argument("line fit: no samples");
  const auto n = static_cast<Eigen::Index>(x.size());
  std::set<double> distinct(x.begin(), x.end());
  if (distinct.size() < 2) {
    double mean = 0;
    for (double v : y) mean += v;
    return {mean / static_cast<double>(y.size()), 0.0};
  }
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a(i, 0) = 1.0;
    a(i, 1) = x[static_cast<std::size_t>(i)];
    b(i) = y[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXd q = solve_least_squares(a, b);
  return {q(0), q(1)};
}

}  // namespace glovebridge::fitting
