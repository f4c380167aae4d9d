// The fit's residuals and Jacobian (identify/fit_residuals.h).
#include "identify/fit_residuals.h"

#include <cmath>

#include <yieldtrack/model/errors.h>

namespace yieldtrack::identify_detail {

Eigen::VectorXd FitResiduals::residuals_of(const FreeOutputModel::Prediction& prediction) const {
  Eigen::VectorXd r(samples_.count);
  Eigen::Index i = 0;
  for (const Eigen::VectorXd& g : prediction.log_output)
    for (Eigen::Index k = 0; k < g.size(); ++k, ++i) {
      r[i] = noise_ == NoiseModel::kRelative
                 ? samples_.data[i] - g[k]
                 : samples_.data[i] - std::exp(g[k] - samples_.dilution_integral[i]);
    }
  return r;
}

Eigen::MatrixXd FitResiduals::jacobian_of(const FreeOutputModel::Prediction& prediction,
                                          const std::vector<Eigen::MatrixXd>& sensitivities) const {
  Eigen::MatrixXd j(samples_.count, model_.parameters());
  Eigen::Index i = 0;
  for (std::size_t e = 0; e < sensitivities.size(); ++e)
    for (Eigen::Index k = 0; k < sensitivities[e].rows(); ++k, ++i) {
      const double factor =
          noise_ == NoiseModel::kRelative
              ? -1.0
              : -std::exp(prediction.log_output[e][k] - samples_.dilution_integral[i]);
      j.row(i) = factor * sensitivities[e].row(k);
    }
  return j;
}

bool FitResiduals::operator()(const Eigen::VectorXd& theta, Eigen::VectorXd& residuals,
                              Eigen::MatrixXd* jacobian, const std::vector<bool>& free) {
  try {
    if (!have_prediction_ || theta != theta_) {
      have_prediction_ = false;
      prediction_ = model_.evaluate(theta);
      theta_ = theta;
      have_prediction_ = true;
    }
    residuals = residuals_of(prediction_);
    if (jacobian != nullptr) {
      const Sensitivities s = log_output_sensitivities(model_, theta, scheme_, free, &prediction_);
      *jacobian = jacobian_of(prediction_, s.jacobian);
    }
    return true;
  } catch (const std::exception& e) {  // InputError, NumericalError: not evaluable here
    last_error_ = e.what();
  }
  return false;
}

}  // namespace yieldtrack::identify_detail
