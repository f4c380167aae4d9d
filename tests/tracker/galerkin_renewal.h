// Test reference for the Galerkin plant: the exact free output for D = D*,
// from the renewal equation for the births b(t) = x(0, t) (characteristics),
// written independently of the plant and of the model library's quadrature:
//   b(t) = int_0^{min(t,A)} k~(a) b(t - a) da + f(t),
//   f(t) = int_t^A k(a) x0(a - t) exp(-D* t - (M(a) - M(a - t))) da   (t < A),
//   y(t) = int_0^{min(t,A)} p(a) S(a) b(t - a) da + (the same with p for t < A),
// S(a) = exp(-D* a - M(a)), M(a) = int_0^a mu (given in closed form by the test).
// Trapezoid rule on the grid t_j = j A / n (second order); the age integrals
// over [t, A] by 40-point Gauss-Legendre. Richardson extrapolation of two grids
// gives the reference used in the tests.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <vector>

#include <yieldtrack/model/quadrature.h>

namespace yieldtrack::testing {

struct RenewalProblem {
  double age_max = 0, dilution = 0;
  std::function<double(double)> cumulative_mortality, kernel, weight, x0;
};

// y(t_j), t_j = j A / n, j = 0 .. ceil(horizon n / A).
inline std::vector<double> renewal_output(const RenewalProblem& problem, int n, double horizon) {
  const double A = problem.age_max, h = A / n, D = problem.dilution;
  const auto& M = problem.cumulative_mortality;
  const int steps = static_cast<int>(std::ceil(horizon / h - 1e-9));
  std::vector<double> kt(n + 1), ps(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double s = std::exp(-D * i * h - M(i * h));
    kt[i] = problem.kernel(i * h) * s;
    ps[i] = problem.weight(i * h) * s;
  }
  // int_t^A f(a) x0(a - t) exp(-D t - (M(a) - M(a - t))) da
  auto transported = [&](const std::function<double(double)>& f, double t) {
    if (t >= A) return 0.0;
    const QuadratureRule rule = gauss_legendre_rule(t, A, 1, 40);
    double sum = 0;
    for (Eigen::Index i = 0; i < rule.nodes.size(); ++i) {
      const double a = rule.nodes(i);
      sum += rule.weights(i) * f(a) * problem.x0(a - t) * std::exp(-D * t - (M(a) - M(a - t)));
    }
    return sum;
  };
  std::vector<double> b(steps + 1), y(steps + 1);
  b[0] = problem.x0(0.0);
  for (int j = 0; j <= steps; ++j) {
    const int top = std::min(j, n);
    if (j > 0) {
      double sum = 0;
      for (int i = 1; i <= top; ++i) sum += (i == top ? 0.5 : 1.0) * kt[i] * b[j - i];
      b[j] = (h * sum + transported(problem.kernel, j * h)) / (1.0 - 0.5 * h * kt[0]);
    }
    double out = 0;
    for (int i = 0; i <= top; ++i) out += ((i == 0 || i == top) ? 0.5 : 1.0) * ps[i] * b[j - i];
    y[j] = (top > 0 ? h * out : 0.0) + transported(problem.weight, j * h);
  }
  return y;
}

// Richardson extrapolation of grids n and 2n, on the coarse grid.
inline std::vector<double> renewal_reference(const RenewalProblem& problem, int n, double horizon) {
  const std::vector<double> coarse = renewal_output(problem, n, horizon);
  const std::vector<double> fine = renewal_output(problem, 2 * n, horizon);
  std::vector<double> y(coarse.size());
  for (std::size_t j = 0; j < y.size(); ++j) y[j] = (4.0 * fine[2 * j] - coarse[j]) / 3.0;
  return y;
}

}  // namespace yieldtrack::testing
