// Composite Gauss-Legendre quadrature on an interval, with panel boundaries
// at given breakpoints (table nodes), so that piecewise-smooth data are
// integrated to near machine precision. Nodes and weights come from Boost.Math.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace yieldtrack {

struct QuadratureRule {
  Eigen::VectorXd nodes;
  Eigen::VectorXd weights;
  double integrate(const Eigen::VectorXd& values) const { return weights.dot(values); }
};

// `panels` equal panels on [lo, hi], further split at `breakpoints` inside
// (lo, hi), with `points` Gauss-Legendre nodes per panel.
QuadratureRule gauss_legendre_rule(double lo, double hi, int panels, int points = 20,
                                   const std::vector<double>& breakpoints = {});

}  // namespace yieldtrack
