// Real roots in [0, 1] of a polynomial in the power basis, p(x) = sum_i a_i x^i,
// as the real eigenvalues of its companion matrix (Eigen). The exact ranges of
// y_ref'/y_ref (B-spline pieces, the polynomial transition) are the values at
// these roots of the derivative and at the ends.
//
// Thread safety: a pure function of its argument.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace yieldtrack {

// Leading coefficients below 1e-13 max|a_i| are dropped; roots within 1e-12
// of [0, 1] are clamped into it; a constant has no roots.
std::vector<double> unit_interval_roots(Eigen::VectorXd a);

}  // namespace yieldtrack
