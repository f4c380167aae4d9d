// Real roots in [0, 1] by the companion matrix (see polynomial_roots.h).
#include "model/polynomial_roots.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace yieldtrack {

std::vector<double> unit_interval_roots(Eigen::VectorXd a) {
  const double scale = a.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) return {};
  int degree = static_cast<int>(a.size()) - 1;
  while (degree > 0 && std::abs(a[degree]) <= 1e-13 * scale) --degree;
  if (degree == 0) return {};
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(degree, degree);
  for (int i = 1; i < degree; ++i) companion(i, i - 1) = 1.0;
  for (int i = 0; i < degree; ++i) companion(i, degree - 1) = -a[i] / a[degree];
  const Eigen::VectorXcd roots =
      Eigen::EigenSolver<Eigen::MatrixXd>(companion, false).eigenvalues();
  std::vector<double> result;
  for (const auto& r : roots)
    if (std::abs(r.imag()) < 1e-9 && r.real() >= -1e-12 && r.real() <= 1 + 1e-12)
      result.push_back(std::clamp(r.real(), 0.0, 1.0));
  return result;
}

}  // namespace yieldtrack
