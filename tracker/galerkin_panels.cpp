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

PanelRule::PanelRule(double lo, double hi, int panels, int points, std::vector<double> breakpoints)
    : points_(points) {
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

  bounds_ = panel_bounds(lo, hi, panels, breakpoints);
  const Eigen::Index count = static_cast<Eigen::Index>(bounds_.size() - 1) * points;
  rule_.nodes.resize(count);
  rule_.weights.resize(count);
  for (std::size_t p = 0; p + 1 < bounds_.size(); ++p) {
    const double mid = 0.5 * (bounds_[p] + bounds_[p + 1]);
    const double half = 0.5 * (bounds_[p + 1] - bounds_[p]);
    rule_.nodes.segment(p * points, points) = (mid + half * x.array()).matrix();
    rule_.weights.segment(p * points, points) = half * w;
  }
}

Eigen::VectorXd PanelRule::derivative(const Eigen::VectorXd& values) const {
  Eigen::VectorXd result(values.size());
  for (std::size_t p = 0; p + 1 < bounds_.size(); ++p) {
    const double half = 0.5 * (bounds_[p + 1] - bounds_[p]);
    result.segment(p * points_, points_) =
        differentiation_ * values.segment(p * points_, points_) / half;
  }
  return result;
}

Eigen::VectorXcd PanelRule::tail_integral(const Eigen::VectorXcd& values) const {
  Eigen::VectorXcd result(values.size());
  std::complex<double> later = 0.0;  // integral over the panels after the current one
  for (std::size_t p = bounds_.size() - 1; p-- > 0;) {
    const double half = 0.5 * (bounds_[p + 1] - bounds_[p]);
    const auto segment = values.segment(p * points_, points_);
    result.segment(p * points_, points_) =
        (half * (right_integration_.cast<std::complex<double>>() * segment)).array() + later;
    later += rule_.weights.segment(p * points_, points_).cast<std::complex<double>>().dot(segment);
  }
  return result;
}

// On panel p: int_{lo}^{a_i} f = (earlier panels) + int_{panel} f - int_{a_i}^{end} f.
Eigen::VectorXd PanelRule::cumulative_integral(const Eigen::VectorXd& values) const {
  Eigen::VectorXd result(values.size());
  double earlier = 0.0;  // integral over the panels before the current one
  for (std::size_t p = 0; p + 1 < bounds_.size(); ++p) {
    const double half = 0.5 * (bounds_[p + 1] - bounds_[p]);
    const auto segment = values.segment(p * points_, points_);
    const double through = earlier + rule_.weights.segment(p * points_, points_).dot(segment);
    result.segment(p * points_, points_) =
        (through - half * (right_integration_ * segment).array()).matrix();
    earlier = through;
  }
  return result;
}

}  // namespace yieldtrack
