// Bounded nonlinear least squares by Ceres Solver, for the fit's residuals:
//   min_theta 1/2 sum_i rho(r_i(theta)^2),   lower <= theta <= upper,
// Levenberg-Marquardt with a dense QR, in scaled variables theta_j / s_j.
// Every residual is one residual block (so that a robust loss acts per
// sample); all of them are computed together, once per point, by an
// EvaluationCallback (one plant per parameter value, tracker/plant.h).
// Parameters may be held fixed (the profile likelihood).
// The covariance (J^T J)^+ at a point is Ceres's Covariance (DENSE_SVD,
// terms with eigenvalue ratio below 1e-14 dropped: rank deficiency is
// reported, not inverted).
//
// Thread safety: functions of their arguments; each call has its own Ceres
// problem, so calls on different threads do not interfere.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include <yieldtrack/identify/fit_spec.h>

namespace yieldtrack::identify_detail {

// r(theta), and with `jacobian` non-null its Jacobian (columns of fixed
// parameters need not be filled). Returns false when the point cannot be
// evaluated (no D*, a non-positive output): the search steps back.
using ResidualFunction =
    std::function<bool(const Eigen::VectorXd& theta, Eigen::VectorXd& residuals,
                       Eigen::MatrixXd* jacobian, const std::vector<bool>& free)>;

struct LeastSquaresProblem {
  ResidualFunction residuals;
  int residual_count = 0;
  std::vector<double> lower, upper, scale;  // per parameter
  RobustLoss loss;
  int max_iterations = 100;
};

struct LeastSquaresResult {
  Eigen::VectorXd theta;
  double cost = 0;            // 1/2 sum rho(r_i^2)
  double sum_of_squares = 0;  // sum r_i^2 at theta
  int iterations = 0;
  bool converged = false;   // Ceres reported CONVERGENCE
  bool usable = false;      // the search ended at a point that could be evaluated
  std::string termination;  // Ceres's message
};

// From `start`; parameters with free[j] false stay at start[j]. NumericalError
// when Ceres fails.
LeastSquaresResult minimise(const LeastSquaresProblem& problem, const Eigen::VectorXd& start,
                            const std::vector<bool>& free);

struct JacobianCovariance {
  Eigen::MatrixXd matrix;  // (J^T J)^+ in theta's units (NaN if Ceres failed)
  bool computed = false;
  int rank = 0;                // of J (in scaled variables), by its singular values
  Eigen::MatrixXd null_space;  // columns: directions in theta the data do not see (scaled)
};

JacobianCovariance jacobian_covariance(const LeastSquaresProblem& problem,
                                       const Eigen::VectorXd& theta);

}  // namespace yieldtrack::identify_detail
