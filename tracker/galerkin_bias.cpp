// The Galerkin steady state against Pi(x0) (tracker/galerkin_bias.h).
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/number_text.h>
#include <yieldtrack/tracker/galerkin_bias.h>

namespace yieldtrack {

GalerkinBias galerkin_bias(const GalerkinPlant& plant, double exact_projection) {
  const Eigen::MatrixXd dynamics = plant.mass().lu().solve(plant.stiffness());  // M^{-1}N
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(dynamics);
  if (solver.info() != Eigen::Success)
    throw NumericalError("galerkin: the eigenvalues of M^{-1}N did not converge");
  const double dilution = plant.scaling_dilution();
  Eigen::Index star = 0;
  for (Eigen::Index i = 1; i < solver.eigenvalues().size(); ++i)
    if (std::abs(solver.eigenvalues()[i] - dilution) <
        std::abs(solver.eigenvalues()[star] - dilution))
      star = i;
  const Eigen::MatrixXcd vectors = solver.eigenvectors();
  const Eigen::VectorXcd modes =
      vectors.fullPivLu().solve(plant.initial_weights().cast<std::complex<double>>());
  const std::complex<double> limit =
      modes[star] * plant.output_weights().cast<std::complex<double>>().dot(vectors.col(star));
  GalerkinBias bias;
  bias.galerkin_limit = limit.real();
  bias.exact_limit = exact_projection;
  bias.relative = std::abs(bias.galerkin_limit / exact_projection - 1.0);
  return bias;
}

std::optional<std::string> galerkin_bias_warning(const GalerkinPlant& plant,
                                                 double exact_projection) {
  const GalerkinBias bias = galerkin_bias(plant, exact_projection);
  if (!(bias.relative > kGalerkinBiasLimit)) return std::nullopt;
  return "steady-state bias: the Galerkin output converges to " + significant(bias.galerkin_limit) +
         " x e^{int (D* - D)} but the exact plant to Pi(x0) = " + significant(bias.exact_limit) +
         " (relative difference " + significant(bias.relative, 3) +
         " > 1e-3): the Galerkin run tracks the wrong steady state; use more pairs, \"basis\": "
         "\"modal\" or the characteristics plant";
}

}  // namespace yieldtrack
