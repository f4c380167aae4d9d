// Composite Gauss-Legendre rules and the Legendre-form panel interpolant.
#include <algorithm>
#include <array>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <mutex>
#include <optional>
#include <utility>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/quadrature.h>

namespace yieldtrack {

namespace {

// Nodes and weights on [-1, 1] (ascending), Legendre polynomials at the
// nodes and the cumulative integration matrix C(i, j) = int_{-1}^{x_i} l_j.
struct Reference {
  Eigen::VectorXd nodes, weights;
  Eigen::MatrixXd legendre;    // legendre(n, k) = P_n(x_k)
  Eigen::MatrixXd transform;   // T(n, k) = (2n+1)/2 w_k P_n(x_k): Legendre coefficients c = T f
  Eigen::MatrixXd cumulative;  // C as above
};

template <unsigned N>
std::pair<Eigen::VectorXd, Eigen::VectorXd> boost_nodes() {
  using Rule = boost::math::quadrature::gauss<double, N>;
  const auto& x = Rule::abscissa();  // non-negative half, x[0] = 0 for odd N
  const auto& w = Rule::weights();
  Eigen::VectorXd nodes(N), weights(N);
  const int half = static_cast<int>(x.size());
  const bool odd = N % 2 == 1;
  int k = 0;
  for (int i = half - 1; i >= (odd ? 1 : 0); --i, ++k) nodes[k] = -x[i], weights[k] = w[i];
  if (odd) nodes[k] = 0.0, weights[k] = w[0], ++k;
  for (int i = odd ? 1 : 0; i < half; ++i, ++k) nodes[k] = x[i], weights[k] = w[i];
  return {nodes, weights};
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> nodes_for(int points) {
  switch (points) {
    case 2:
      return boost_nodes<2>();
    case 3:
      return boost_nodes<3>();
    case 4:
      return boost_nodes<4>();
    case 5:
      return boost_nodes<5>();
    case 6:
      return boost_nodes<6>();
    case 7:
      return boost_nodes<7>();
    case 8:
      return boost_nodes<8>();
    case 10:
      return boost_nodes<10>();
    case 12:
      return boost_nodes<12>();
    case 15:
      return boost_nodes<15>();
    case 16:
      return boost_nodes<16>();
    case 20:
      return boost_nodes<20>();
    case 24:
      return boost_nodes<24>();
    case 25:
      return boost_nodes<25>();
    case 30:
      return boost_nodes<30>();
    case 32:
      return boost_nodes<32>();
    case 40:
      return boost_nodes<40>();
    default:
      throw InputError("quadrature.points", std::to_string(points),
                       "must be one of 2-8, 10, 12, 15, 16, 20, 24, 25, 30, 32, 40");
  }
}

// P_0..P_{n-1} at x, and the integrals int_{-1}^x P_0..P_{n-1}.
void legendre_values(double x, int n, Eigen::Ref<Eigen::VectorXd> p,
                     Eigen::Ref<Eigen::VectorXd> integral) {
  Eigen::VectorXd q(n + 1);
  q[0] = 1.0;
  if (n >= 1) q[1] = x;
  for (int m = 1; m < n; ++m) q[m + 1] = ((2 * m + 1) * x * q[m] - m * q[m - 1]) / (m + 1);
  for (int m = 0; m < n; ++m) {
    p[m] = q[m];
    integral[m] = m == 0 ? x + 1.0 : (q[m + 1] - q[m - 1]) / (2 * m + 1);
  }
}

Reference make_reference(int points) {
  Reference r;
  std::tie(r.nodes, r.weights) = nodes_for(points);
  r.legendre.resize(points, points);
  Eigen::MatrixXd integrals(points, points);  // integrals(n, i) = int_{-1}^{x_i} P_n
  for (int i = 0; i < points; ++i)
    legendre_values(r.nodes[i], points, r.legendre.col(i), integrals.col(i));
  // Interpolant coefficients c = T f with T(n, j) = (2n+1)/2 w_j P_n(x_j)
  // (discrete orthogonality is exact up to degree 2N-1).
  r.transform.resize(points, points);
  for (int n = 0; n < points; ++n)
    for (int j = 0; j < points; ++j)
      r.transform(n, j) = 0.5 * (2 * n + 1) * r.weights[j] * r.legendre(n, j);
  r.cumulative = integrals.transpose() * r.transform;
  return r;
}

// Each rule is built at its first use (std::call_once per number of points:
// thread-safe initialisation, then reads of immutable data without a lock; a
// process builds only the rules it uses).
const Reference& reference(int points) {
  if (points < 0 || points > kMostGaussPoints) nodes_for(points);  // throws
  static std::array<std::once_flag, kMostGaussPoints + 1> built;
  static std::array<std::optional<Reference>, kMostGaussPoints + 1> table;
  // An unsupported count throws (InputError) and leaves its flag unset.
  std::call_once(built[points], [points] { table[points] = make_reference(points); });
  return *table[points];
}

}  // namespace

bool gauss_legendre_supported(int points) {
  try {
    nodes_for(points);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

QuadratureRule gauss_legendre_rule(double lo, double hi, int panels, int points,
                                   const std::vector<double>& breakpoints) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi))
    throw InputError("quadrature.interval",
                     "[" + format_number(lo) + ", " + format_number(hi) + "]",
                     "must be a finite interval with lo < hi");
  if (panels < 1)
    throw InputError("quadrature.panels", std::to_string(panels), "must be at least 1");
  reference(points);  // throws for an unsupported count
  std::vector<double> edges;
  for (int j = 0; j <= panels; ++j) edges.push_back(lo + (hi - lo) * j / panels);
  edges.back() = hi;
  const double merge = 1e-12 * (hi - lo);
  for (double b : breakpoints)
    if (b > lo + merge && b < hi - merge) edges.push_back(b);
  std::sort(edges.begin(), edges.end());
  std::vector<double> unique{edges.front()};
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i] - unique.back() > merge) unique.push_back(edges[i]);
  unique.back() = hi;

  return gauss_legendre_rule_on(unique, points);
}

QuadratureRule gauss_legendre_rule_on(const std::vector<double>& unique, int points) {
  const Reference& ref = reference(points);
  if (unique.size() < 2 || !std::is_sorted(unique.begin(), unique.end()))
    throw InputError("quadrature.edges", std::to_string(unique.size()) + " edges",
                     "needs at least two ascending panel edges");
  QuadratureRule rule;
  rule.edges = unique;
  rule.points = points;
  const int count = rule.panel_count();
  rule.nodes.resize(count * points);
  rule.weights.resize(count * points);
  for (int j = 0; j < count; ++j) {
    const double half = 0.5 * (unique[j + 1] - unique[j]);
    const double mid = 0.5 * (unique[j + 1] + unique[j]);
    rule.nodes.segment(j * points, points) = (mid + half * ref.nodes.array()).matrix();
    rule.weights.segment(j * points, points) = half * ref.weights;
  }
  return rule;
}

std::vector<int> unresolved_panels(const QuadratureRule& rule, const Eigen::VectorXd& values,
                                   double scale, double tolerance) {
  const int n = rule.points;
  std::vector<int> panels;
  if (n < 3) return panels;
  const Reference& ref = reference(n);
  for (int j = 0; j < rule.panel_count(); ++j) {
    const auto f = values.segment(j * n, n);
    const double last =
        std::abs(ref.transform.row(n - 1).dot(f)) + std::abs(ref.transform.row(n - 2).dot(f));
    if (!(last <= tolerance * scale)) panels.push_back(j);
  }
  return panels;
}

GaussLegendreUnit gauss_legendre_unit(int points) {
  const Reference& ref = reference(points);
  return {ref.nodes, ref.weights};
}

int QuadratureRule::panel_of(double x) const {
  auto upper = std::upper_bound(edges.begin(), edges.end(), x);
  int panel = static_cast<int>(upper - edges.begin()) - 1;
  return std::clamp(panel, 0, panel_count() - 1);
}

Eigen::VectorXd QuadratureRule::cumulative(const Eigen::VectorXd& values) const {
  const Reference& ref = reference(points);
  Eigen::VectorXd result(values.size());
  double before = 0.0;
  for (int j = 0; j < panel_count(); ++j) {
    const double half = 0.5 * (edges[j + 1] - edges[j]);
    const auto f = values.segment(j * points, points);
    result.segment(j * points, points) = (before + (half * (ref.cumulative * f)).array()).matrix();
    before += weights.segment(j * points, points).dot(f);
  }
  return result;
}

Eigen::VectorXd QuadratureRule::tail(const Eigen::VectorXd& values) const {
  const Reference& ref = reference(points);
  Eigen::VectorXd result(values.size());
  double after = 0.0;
  for (int j = panel_count() - 1; j >= 0; --j) {
    const double half = 0.5 * (edges[j + 1] - edges[j]);
    const auto f = values.segment(j * points, points);
    const double panel = weights.segment(j * points, points).dot(f);
    // int_{x_i}^{hi} = panel - int_{lo}^{x_i}
    result.segment(j * points, points) =
        ((after + panel) - (half * (ref.cumulative * f)).array()).matrix();
    after += panel;
  }
  return result;
}

PanelInterpolant::PanelInterpolant(const QuadratureRule& rule, const Eigen::VectorXd& values) {
  rule_.edges = rule.edges;
  rule_.points = rule.points;
  const int n = rule.points, panels = rule.panel_count();
  // All panels at once: the columns of the values, one panel each, times T.
  coefficients_.noalias() =
      reference(n).transform * Eigen::Map<const Eigen::MatrixXd>(values.data(), n, panels);
  before_.resize(panels);
  double before = 0.0;
  for (int j = 0; j < panels; ++j) {
    before_[j] = before;
    before += rule.weights.segment(j * n, n).dot(values.segment(j * n, n));
  }
}

double PanelInterpolant::operator()(double x) const {
  const int j = rule_.panel_of(x);
  const double lo = rule_.edges[j], hi = rule_.edges[j + 1];
  const double xi = std::clamp((2 * x - lo - hi) / (hi - lo), -1.0, 1.0);
  // Clenshaw-free: the three-term recurrence summed on the fly.
  double p0 = 1.0, p1 = xi, sum = coefficients_(0, j);
  const int n = rule_.points;
  if (n > 1) sum += coefficients_(1, j) * p1;
  for (int m = 1; m + 1 < n; ++m) {
    const double p2 = ((2 * m + 1) * xi * p1 - m * p0) / (m + 1);
    sum += coefficients_(m + 1, j) * p2;
    p0 = p1;
    p1 = p2;
  }
  return sum;
}

double PanelInterpolant::derivative(double x) const {
  const int j = rule_.panel_of(x);
  const double lo = rule_.edges[j], hi = rule_.edges[j + 1];
  const double xi = std::clamp((2 * x - lo - hi) / (hi - lo), -1.0, 1.0);
  // P_m and P_m' together: P'_{m+1} = P'_{m-1} + (2m+1) P_m.
  double p0 = 1.0, p1 = xi, d0 = 0.0, d1 = 1.0, sum = 0.0;
  const int n = rule_.points;
  if (n > 1) sum += coefficients_(1, j);
  for (int m = 1; m + 1 < n; ++m) {
    const double p2 = ((2 * m + 1) * xi * p1 - m * p0) / (m + 1), d2 = d0 + (2 * m + 1) * p1;
    sum += coefficients_(m + 1, j) * d2;
    p0 = p1, p1 = p2, d0 = d1, d1 = d2;
  }
  return 2.0 / (hi - lo) * sum;
}

double PanelInterpolant::panel_start(int panel) const {
  double sum = 0.0, sign = 1.0;
  for (int m = 0; m < rule_.points; ++m, sign = -sign) sum += sign * coefficients_(m, panel);
  return sum;
}

double PanelInterpolant::panel_end(int panel) const { return coefficients_.col(panel).sum(); }

double PanelInterpolant::panel_integral(int panel, double x) const {
  const double lo = rule_.edges[panel], hi = rule_.edges[panel + 1];
  const double xi = std::clamp((2 * x - lo - hi) / (hi - lo), -1.0, 1.0);
  // int_{-1}^{xi} P_0 = xi + 1, int_{-1}^{xi} P_m = (P_{m+1} - P_{m-1}) / (2m+1):
  // the recurrence summed on the fly, without storage.
  const auto c = coefficients_.col(panel);
  double sum = c(0) * (xi + 1.0), p_before = 1.0, p = xi;
  for (int m = 1; m < rule_.points; ++m) {
    const double p_after = ((2 * m + 1) * xi * p - m * p_before) / (m + 1);
    sum += c(m) * (p_after - p_before) / (2 * m + 1);
    p_before = p;
    p = p_after;
  }
  return 0.5 * (hi - lo) * sum;
}

double PanelInterpolant::integral(double x) const {
  const int j = rule_.panel_of(x);
  return before_[j] + panel_integral(j, x);
}

}  // namespace yieldtrack

namespace yieldtrack {

PanelInterpolant PanelInterpolant::linear_combination(double alpha, const PanelInterpolant& x,
                                                      double beta, const PanelInterpolant& y) {
  PanelInterpolant result;
  result.rule_ = x.rule_;
  result.coefficients_ = alpha * x.coefficients_ + beta * y.coefficients_;
  result.before_ = alpha * x.before_ + beta * y.before_;
  return result;
}

}  // namespace yieldtrack
