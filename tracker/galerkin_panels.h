// Piecewise spectral collocation on [lo, hi] for the Galerkin plant.
//
// Composite Gauss-Legendre nodes (panel boundaries at the breakpoints of the
// data, as model/quadrature.h), plus on each panel the matrices that act on
// the degree (points - 1) interpolant of nodal values:
//   derivative      f'(a_i)               D = V' V^{-1}
//   tail integral   int_{a_i}^{hi} f(s) ds (later panels + int_{a_i}^{end} of the interpolant)
// with V_in = P_n(x_i) (Legendre), V^{-1} = diag((2n+1)/2) V^T diag(w) exactly
// (discrete orthogonality at the Gauss nodes) and
//   int_{-1}^{x} P_n = (P_{n+1}(x) - P_{n-1}(x)) / (2n+1),  n >= 1.
// For data analytic on each panel both are accurate to near machine precision.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include <yieldtrack/model/quadrature.h>

namespace yieldtrack {

class PanelRule {
 public:
  // `panels` equal panels, split further at `breakpoints` inside (lo, hi).
  PanelRule(double lo, double hi, int panels, int points, std::vector<double> breakpoints);

  // The composite rule with its panel structure (edges, points): its
  // cumulative() gives int_{lo}^{a_i} f.
  const QuadratureRule& rule() const { return rule_; }
  const Eigen::VectorXd& nodes() const { return rule_.nodes; }
  const Eigen::VectorXd& weights() const { return rule_.weights; }
  Eigen::Index size() const { return rule_.nodes.size(); }

  Eigen::VectorXd derivative(const Eigen::VectorXd& values) const;       // f'(a_i)
  Eigen::VectorXcd tail_integral(const Eigen::VectorXcd& values) const;  // int_{a_i}^{hi} f

 private:
  QuadratureRule rule_;                // nodes, weights, panel edges and points per panel
  Eigen::MatrixXd differentiation_;    // on [-1, 1]
  Eigen::MatrixXd right_integration_;  // R_ij = int_{x_i}^{1} l_j, on [-1, 1]
};

}  // namespace yieldtrack
