#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>

#include "model/polynomial_roots.h"
#include <yieldtrack/model/bspline_reference.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {

BsplineLogReference::BsplineLogReference(BsplineBasis basis, Eigen::VectorXd parameters)
    : basis_(std::move(basis)), parameters_(std::move(parameters)) {
  if (parameters_.size() != basis_.num_parameters())
    throw InputError("coefficients", std::to_string(parameters_.size()) + " values",
                     "must have " + std::to_string(basis_.num_parameters()) + " entries");
  if (!parameters_.allFinite())
    throw InputError("coefficients", "", "must be finite (they are ln y_ref)");
  for (int r = 0; r <= std::min(2, basis_.degree()); ++r)
    coefficients_[r] = basis_.derivative_coefficients(parameters_, r);
}

bool BsplineLogReference::beyond_hold(double t) const {
  return !basis_.is_periodic() && t > basis_.domain_end();
}

double BsplineLogReference::local_time(double t) const {
  if (basis_.is_periodic()) return t;  // the basis reduces modulo T
  return std::clamp(t, 0.0, basis_.domain_end());
}

double BsplineLogReference::log_value(double t) const {
  return basis_.evaluate_coefficients(coefficients_[0], local_time(t), 0);
}

double BsplineLogReference::log_derivative(double t) const {
  if (beyond_hold(t) || t < 0.0) return 0.0;
  return basis_.evaluate_coefficients(coefficients_[1], local_time(t), 1);
}

double BsplineLogReference::log_second_derivative(double t) const {
  if (beyond_hold(t) || t < 0.0 || basis_.degree() < 2) return 0.0;
  return basis_.evaluate_coefficients(coefficients_[2], local_time(t), 2);
}

double BsplineLogReference::value(double t) const { return std::exp(log_value(t)); }

double BsplineLogReference::derivative(double t) const { return log_derivative(t) * value(t); }

ReferenceTail BsplineLogReference::tail() const {
  return {
      basis_.is_periodic() ? ReferenceTail::Kind::kPeriodic : ReferenceTail::Kind::kConstantAfter,
      basis_.domain_end()};
}

std::vector<double> BsplineLogReference::breakpoints() const {
  std::vector<double> points = basis_.breakpoints();
  if (points.size() <= 2) return {};
  return {points.begin() + 1, points.end() - 1};
}

std::string BsplineLogReference::smoothness_defect() const {
  if (basis_.degree() < 2)
    return "a degree-1 spline in ln y has a derivative that jumps at every knot (degree >= 2 "
           "needed)";
  if (basis_.is_periodic()) return {};
  const double T = basis_.domain_end();
  const double end_slope = basis_.evaluate_coefficients(coefficients_[1], T, 1);
  const auto [lo, hi] = convex_hull_log_derivative_range();
  if (std::abs(end_slope) <= 1e-9 * std::max({std::abs(lo), std::abs(hi), 1.0 / T})) return {};
  return "v' = " + format_number(end_slope) + " at the end of the domain t = " + format_number(T) +
         " jumps to 0 where the hold begins (the last coefficients must be "
         "equal, as plan-reference writes them)";
}

std::pair<double, double> BsplineLogReference::convex_hull_log_derivative_range() const {
  const Eigen::VectorXd d = basis_.derivative_map(1) * parameters_;
  double lo = d.minCoeff(), hi = d.maxCoeff();
  if (!basis_.is_periodic()) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);  // the hold
  return {lo, hi};
}

std::optional<std::pair<double, double>> BsplineLogReference::exact_log_derivative_range() const {
  const std::vector<double> points = basis_.breakpoints();
  const int k = basis_.degree();
  double lo = basis_.is_periodic() ? INFINITY : 0.0, hi = basis_.is_periodic() ? -INFINITY : 0.0;
  auto include = [&](double t) {
    const double d = basis_.evaluate_coefficients(coefficients_[1], t, 1);
    lo = std::min(lo, d), hi = std::max(hi, d);
  };
  for (std::size_t s = 0; s + 1 < points.size(); ++s) {
    const double a = points[s], b = points[s + 1], h = b - a;
    // v' on [a, b] from inside the span (v' may jump at knots only for k = 1).
    include(a + 1e-14 * h), include(b - 1e-14 * h), include(0.5 * (a + b));
    if (k < 3) continue;  // v'' constant on the span: v' monotone there
    // v''(a + x h), x in [0, 1], a polynomial of degree k - 2: interpolate at
    // Chebyshev points, then find its real roots in [0, 1].
    const int n = k - 1;
    Eigen::MatrixXd vandermonde(n, n);
    Eigen::VectorXd samples(n);
    for (int i = 0; i < n; ++i) {
      const double x = 0.5 - 0.5 * std::cos(M_PI * (i + 0.5) / n);
      samples[i] = basis_.evaluate_coefficients(coefficients_[2], a + x * h, 2);
      for (int j = 0; j < n; ++j) vandermonde(i, j) = std::pow(x, j);
    }
    const Eigen::VectorXd power = vandermonde.colPivHouseholderQr().solve(samples);
    for (double x : unit_interval_roots(power)) include(a + x * h);
  }
  return std::make_pair(lo, hi);
}

}  // namespace yieldtrack
