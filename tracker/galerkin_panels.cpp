// PanelRule: composite Gauss-Legendre nodes with per-panel spectral
// differentiation and integration (see the header for the formulas).
#include "tracker/galerkin_panels.h"

#include <algorithm>
#include <array>
#include <mutex>
#include <optional>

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

// The differentiation and right-integration matrices on [-1, 1] for `points` Gauss nodes.
SpectralReference make_spectral_reference(int points) {
  const GaussLegendreUnit unit = gauss_legendre_unit(points);  // ascending nodes
  const Eigen::VectorXd& x = unit.nodes;
  const Eigen::VectorXd& w = unit.weights;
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
  SpectralReference r{x, w, slope.leftCols(points) * inverse, {}};
  r.right_integration = (-left * inverse).rowwise() + w.transpose();
  return r;
}

// Built at the first use of each count (std::call_once: thread-safe initialisation, then
// reads of immutable data without a lock).
const SpectralReference& spectral_reference(int points) {
  gauss_legendre_unit(points);  // an unsupported count throws here, as in gauss_legendre_rule
  static std::array<std::once_flag, kMostGaussPoints + 1> built;
  static std::array<std::optional<SpectralReference>, kMostGaussPoints + 1> table;
  std::call_once(built[points], [points] { table[points] = make_spectral_reference(points); });
  return *table[points];
}

}  // namespace

PanelRule::PanelRule(double lo, double hi, int panels, int points,
                     std::vector<double> breakpoints) {
  if (!(hi > lo) || panels < 1 || points < 2)
    throw NumericalError("PanelRule: needs hi > lo, panels >= 1, points >= 2");
  reference_ = &spectral_reference(points);
  const Eigen::VectorXd& x = reference_->nodes;
  const Eigen::VectorXd& w = reference_->weights;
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
  // All panels in one product: column p of the n x panels matrix is panel p's values.
  const int n = rule_.points, panels = rule_.panel_count();
  Eigen::VectorXd result(values.size());
  Eigen::Map<Eigen::MatrixXd> slopes(result.data(), n, panels);
  slopes.noalias() =
      reference_->differentiation * Eigen::Map<const Eigen::MatrixXd>(values.data(), n, panels);
  for (int p = 0; p < panels; ++p) slopes.col(p) /= 0.5 * (rule_.edges[p + 1] - rule_.edges[p]);
  return result;
}

Eigen::VectorXcd PanelRule::exponential(std::complex<double> z) const {
  const int n = rule_.points;
  Eigen::VectorXcd result(size());
  Eigen::ArrayXcd local(n);  // e^{z half x_k} for the current half-width
  double local_half = -1.0;
  for (int p = 0; p < rule_.panel_count(); ++p) {
    const double mid = 0.5 * (rule_.edges[p] + rule_.edges[p + 1]);
    const double half = 0.5 * (rule_.edges[p + 1] - rule_.edges[p]);
    if (half != local_half) {
      local = ((z * half) * reference_->nodes.cast<std::complex<double>>().array()).exp();
      local_half = half;
    }
    result.segment(p * n, n) = std::exp(z * mid) * local;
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
        (half * (reference_->right_integration.cast<std::complex<double>>() * segment)).array() +
        later;
    later += rule_.weights.segment(p * n, n).cast<std::complex<double>>().dot(segment);
  }
  return result;
}

}  // namespace yieldtrack
