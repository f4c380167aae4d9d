// Composite Gauss-Legendre quadrature on an interval, with panel boundaries
// at given breakpoints (table nodes), so that piecewise-smooth data are
// integrated to near machine precision. Nodes and weights come from Boost.Math.
//
// Within a panel the node values define the interpolating polynomial of
// degree points-1; its Legendre expansion gives spectrally accurate running
// integrals (cumulative(), tail()) and values between nodes (PanelInterpolant).
//
// Thread safety: QuadratureRule and PanelInterpolant are values, immutable after construction and
// safe to share read-only; the reference rules are built once (thread-safe static initialisation)
// and then read without a lock.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace yieldtrack {

struct QuadratureRule {
  Eigen::VectorXd nodes;
  Eigen::VectorXd weights;
  double integrate(const Eigen::VectorXd& values) const { return weights.dot(values); }

  // Panel structure (filled by gauss_legendre_rule): panel j spans
  // [edges[j], edges[j+1]] and holds nodes j*points .. j*points+points-1.
  std::vector<double> edges;
  int points = 0;

  int panel_count() const { return static_cast<int>(edges.size()) - 1; }
  int panel_of(double x) const;  // the panel containing x (clamped to the ends)
  // int_lo^{node_i} f and int_{node_i}^hi f from the node values of f.
  Eigen::VectorXd cumulative(const Eigen::VectorXd& values) const;
  Eigen::VectorXd tail(const Eigen::VectorXd& values) const;
};

// `panels` equal panels on [lo, hi], further split at `breakpoints` inside
// (lo, hi), with `points` Gauss-Legendre nodes per panel.
QuadratureRule gauss_legendre_rule(double lo, double hi, int panels, int points = 20,
                                   const std::vector<double>& breakpoints = {});

// The rule with panels [edges[j], edges[j+1]] (ascending, at least two edges),
// `points` Gauss-Legendre nodes per panel.
QuadratureRule gauss_legendre_rule_on(const std::vector<double>& edges, int points);

// The panels of `rule` on which the interpolant of `values` (at its nodes) is
// not resolved: its last two Legendre coefficients, |c_{n-1}| + |c_{n-2}|,
// exceed `tolerance` times `scale`. A smooth function on a panel of its own
// scale has them at rounding level; a panel much wider than that does not.
std::vector<int> unresolved_panels(const QuadratureRule& rule, const Eigen::VectorXd& values,
                                   double scale, double tolerance);

// Points per panel supported by gauss_legendre_rule; none above kMostGaussPoints
// (tables indexed by the count may use it as their size).
bool gauss_legendre_supported(int points);
constexpr int kMostGaussPoints = 40;

// The `points`-point rule on [-1, 1] (ascending nodes), built once and immutable: a rule on
// one panel [lo, hi] without building a QuadratureRule has the nodes mid + half x_i and the
// weights half w_i (mid, half = (hi +- lo) / 2), the same numbers gauss_legendre_rule gives.
struct GaussLegendreUnit {
  const Eigen::VectorXd& nodes;
  const Eigen::VectorXd& weights;
};
GaussLegendreUnit gauss_legendre_unit(int points);

// The polynomial interpolant of node values on each panel, in Legendre form:
// its value, its slope and its integral from the rule's lower end at any x.
class PanelInterpolant {
 public:
  PanelInterpolant(const QuadratureRule& rule, const Eigen::VectorXd& values);
  double operator()(double x) const;
  double derivative(double x) const;                 // d/dx of the interpolant
  double integral(double x) const;                   // int_lo^x of the interpolant
  double panel_integral(int panel, double x) const;  // int_{edges[panel]}^x, x in the panel
  // The panel's polynomial at its two ends (P_n(-1) = (-1)^n, P_n(1) = 1).
  double panel_start(int panel) const;
  double panel_end(int panel) const;
  // alpha x + beta y for two interpolants on the same rule.
  static PanelInterpolant linear_combination(double alpha, const PanelInterpolant& x, double beta,
                                             const PanelInterpolant& y);

 private:
  PanelInterpolant() = default;
  QuadratureRule rule_;           // panel structure only (nodes and weights left empty)
  Eigen::MatrixXd coefficients_;  // points x panels
  Eigen::VectorXd before_;        // int_lo^{edges[j]}
};

}  // namespace yieldtrack
