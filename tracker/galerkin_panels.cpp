// PanelRule: composite Gauss-Legendre nodes with per-panel spectral
// differentiation and integration (see the header for the formulas).
#include "tracker/galerkin_panels.h"

#include <algorithm>
#include <numeric>

#include <yieldtrack/model/errors.h>

namespace yieldtrack {

namespace {

// Legendre polynomials P_0..P_m and their derivatives at x (three-term recurrences).
using RowRef = Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>>;

void legendre(double x, int m, RowRef value, RowRef slope) {
  value(0) = 1.0;
  slope(0) = 0.0;
  if (m == 0) return;
  value(1) = x;
  slope(1) = 1.0;
  for (int n = 1; n < m; ++n) {
    value(n + 1) = ((2.0 * n + 1.0) * x * value(n) - n * value(n - 1)) / (n + 1.0);
    slope(n + 1) = slope(n - 1) + (2.0 * n + 1.0) * value(n);
  }
}

std::vector<double> panel_bounds(double lo, double hi, int panels,
                                 const std::vector<double>& breakpoints) {
  std::vector<double> bounds;
  for (int i = 0; i <= panels; ++i) bounds.push_back(lo + (hi - lo) * i / panels);
  for (double b : breakpoints)
    if (b > lo && b < hi) bounds.push_back(b);
  std::sort(bounds.begin(), bounds.end());
  const double gap = 1e-10 * (hi - lo);
  std::vector<double> merged{bounds.front()};
  for (double b : bounds)
    if (b - merged.back() > gap) merged.push_back(b);
  merged.back() = hi;
  return merged;
}

}  // namespace

PanelRule::PanelRule(double lo, double hi, int panels, int points,
                     std::vector<double> breakpoints) {
  if (!(hi > lo) || panels < 1 || points < 2)
    throw NumericalError("PanelRule: needs hi > lo, panels >= 1, points >= 2");
  const QuadratureRule reference = gauss_legendre_rule(-1.0, 1.0, 1, points);
  std::vector<int> order(points);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int i, int j) { return reference.nodes(i) < reference.nodes(j); });
  Eigen::VectorXd x(points), w(points);
  for (int i = 0; i < points; ++i) {
    x(i) = reference.nodes(order[i]);
    w(i) = reference.weights(order[i]);
  }
  // V (values), V' (slopes) and W_in = int_{-1}^{x_i} P_n; one extra degree for the integral.
  Eigen::MatrixXd value(points, points + 1), slope(points, points + 1);
  for (int i = 0; i < points; ++i) legendre(x(i), points, value.row(i), slope.row(i));
  Eigen::MatrixXd left(points, points);
  for (int i = 0; i < points; ++i) {
    left(i, 0) = x(i) + 1.0;
    for (int n = 1; n < points; ++n)
      left(i, n) = (value(i, n + 1) - value(i, n - 1)) / (2.0 * n + 1.0);
  }
  Eigen::MatrixXd inverse = value.leftCols(points).transpose() * w.asDiagonal();
  for (int n = 0; n < points; ++n) inverse.row(n) *= (2.0 * n + 1.0) / 2.0;
  differentiation_ = slope.leftCols(points) * inverse;
  right_integration_ = (-left * inverse).rowwise() + w.transpose();

  rule_.edges = panel_bounds(lo, hi, panels, breakpoints);
  rule_.points = points;
  const Eigen::Index count = static_cast<Eigen::Index>(rule_.panel_count()) * points;
  rule_.nodes.resize(count);
  rule_.weights.resize(count);
  for (int p = 0; p < rule_.panel_count(); ++p) {
    const double mid = 0.5 * (rule_.edges[p] + rule_.edges[p + 1]);
    const double half = 0.5 * (rule_.edges[p + 1] - rule_.edges[p]);
    rule_.nodes.segment(p * points, points) = (mid + half * x.array()).matrix();
    rule_.weights.segment(p * points, points) = half * w;
  }
}

Eigen::VectorXd PanelRule::derivative(const Eigen::VectorXd& values) const {
  Eigen::VectorXd result(values.size());
  const int n = rule_.points;
  for (int p = 0; p < rule_.panel_count(); ++p) {
    const double half = 0.5 * (rule_.edges[p + 1] - rule_.edges[p]);
    result.segment(p * n, n) = differentiation_ * values.segment(p * n, n) / half;
  }
  return result;
}

Eigen::VectorXcd PanelRule::tail_integral(const Eigen::VectorXcd& values) const {
  Eigen::VectorXcd result(values.size());
  std::complex<double> later = 0.0;  // integral over the panels after the current one
  const int n = rule_.points;
  for (int p = rule_.panel_count() - 1; p >= 0; --p) {
    const double half = 0.5 * (rule_.edges[p + 1] - rule_.edges[p]);
    const auto segment = values.segment(p * n, n);
    result.segment(p * n, n) =
        (half * (right_integration_.cast<std::complex<double>>() * segment)).array() + later;
    later += rule_.weights.segment(p * n, n).cast<std::complex<double>>().dot(segment);
  }
  return result;
}

}  // namespace yieldtrack
