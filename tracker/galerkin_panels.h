// Piecewise spectral collocation on [lo, hi] for the Galerkin plant.
//
// Composite Gauss-Legendre nodes (panel boundaries at the breakpoints of the
// data, as model/quadrature.h), plus on each panel the matrices that act on
// the degree (points - 1) interpolant of nodal values:
//   derivative      f'(a_i)               D = V' V^{-1}
//   tail integral   int_{a_i}^{hi} f(s) ds (later panels + int_{a_i}^{end} of the interpolant)
// and the exponential e^{z a_i}: a node is a_i = m_p + h_p x_k (panel middle m_p, half-width
// h_p, reference node x_k), so e^{z a_i} = e^{z m_p} e^{z h_p x_k}, one exponential per
// panel plus one per reference node and distinct half-width, instead of one per node
// (a relative error of a few ulp, against one for e^{z a_i} directly).
// with V_in = P_n(x_i) (Legendre), V^{-1} = diag((2n+1)/2) V^T diag(w) exactly
// (discrete orthogonality at the Gauss nodes) and
//   int_{-1}^{x} P_n = (P_{n+1}(x) - P_{n-1}(x)) / (2n+1),  n >= 1.
// For data analytic on each panel both are accurate to near machine precision.
// The matrices on [-1, 1] are built once per number of points and shared.
//
// Thread safety: immutable after construction; the shared matrices are built under
// std::call_once, so rules may be made and used on many threads at once.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <vector>

#include <yieldtrack/model/quadrature.h>

namespace yieldtrack {

// The reference panel [-1, 1]: ascending Gauss nodes and weights, D and R.
struct SpectralReference {
  Eigen::VectorXd nodes, weights;
  Eigen::MatrixXd differentiation;    // D = V' V^{-1}
  Eigen::MatrixXd right_integration;  // R_ij = int_{x_i}^{1} l_j
};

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
  Eigen::VectorXcd exponential(std::complex<double> z) const;            // e^{z a_i}

 private:
  QuadratureRule rule_;                 // nodes, weights, panel edges and points per panel
  const SpectralReference* reference_;  // shared, lives as long as the process
};

}  // namespace yieldtrack
