// Sensitivities of g = ln <p, u[tau]> (identify/free_output_model.h) to the
// estimated constants, by differences of the exact plant's output:
//   kCentral     (g(theta + h e_j) - g(theta - h e_j)) / 2h, h = 1e-4 s_j:
//                error O(h^2), about 1e-8 relative; what the search uses.
//   kRichardson  (8 (g(+h) - g(-h)) - (g(+2h) - g(-2h))) / 12h, h = 1e-2 s_j:
//                error O(h^4), about 1e-9 relative; what the covariance,
//                the band, the profiles' end points and the design use.
// s_j is the parameter's scale (parameter_scale). Near a bound the stencil
// turns one-sided with the same order (points theta + k h, k = 0..2 or 0..4,
// on the side inside the bounds). A profile-only name rebuilds only the
// profiles that use it; the other experiments' columns are zero. The
// accuracy is checked against a closed form in
// tests/identify/sensitivity_test.cpp.
//
// Thread safety: pure functions of their arguments; safe from any thread.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include <yieldtrack/identify/free_output_model.h>

namespace yieldtrack {

enum class DifferenceScheme { kCentral, kRichardson };

// |initial| when it is not zero, else (upper - lower) / 2.
double parameter_scale(const EstimatedConstant& e);

struct Sensitivities {
  FreeOutputModel::Prediction value;      // g and D* at theta
  std::vector<Eigen::MatrixXd> jacobian;  // per experiment: d g(tau_i) / d theta_j
  Eigen::RowVectorXd dilution_gradient;   // d D* / d theta_j
};

// Columns j with free[j] false are zero (free empty: all free). `value`, when
// given, is the prediction at theta (saves one evaluation).
Sensitivities log_output_sensitivities(const FreeOutputModel& model, const Eigen::VectorXd& theta,
                                       DifferenceScheme scheme, const std::vector<bool>& free = {},
                                       const FreeOutputModel::Prediction* value = nullptr);

}  // namespace yieldtrack
