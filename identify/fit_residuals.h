// The fit's residuals r(theta) and their Jacobian (identify/fit.h):
//   relative:  r_i = z_i - g_i,                       dr/dtheta = -dg/dtheta
//   absolute:  r_i = y_i - exp(g_i - theta_i) = y_i - yhat_i,   dr/dtheta = -yhat_i dg/dtheta
// with g from identify/free_output_model.h and dg/dtheta from
// identify/sensitivity.h. The last prediction is kept, so that Ceres's
// residual-only and residual-and-Jacobian calls at one point cost one plant
// each. A point where the model cannot be evaluated gives false (and the
// message in last_error()).
//
// Thread safety: not thread-safe (the kept prediction); one instance per search.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "identify/fit_samples.h"
#include <yieldtrack/identify/free_output_model.h>
#include <yieldtrack/identify/sensitivity.h>

namespace yieldtrack::identify_detail {

class FitResiduals {
 public:
  FitResiduals(const FreeOutputModel& model, const FitSamples& samples, NoiseModel noise,
               DifferenceScheme scheme)
      : model_(model), samples_(samples), noise_(noise), scheme_(scheme) {}

  bool operator()(const Eigen::VectorXd& theta, Eigen::VectorXd& residuals,
                  Eigen::MatrixXd* jacobian, const std::vector<bool>& free);
  const std::string& last_error() const { return last_error_; }

  // r and dr/dtheta from a prediction and its sensitivities (rows: the samples).
  Eigen::VectorXd residuals_of(const FreeOutputModel::Prediction& prediction) const;
  Eigen::MatrixXd jacobian_of(const FreeOutputModel::Prediction& prediction,
                              const std::vector<Eigen::MatrixXd>& sensitivities) const;

 private:
  const FreeOutputModel& model_;
  const FitSamples& samples_;
  NoiseModel noise_;
  DifferenceScheme scheme_;
  Eigen::VectorXd theta_;
  FreeOutputModel::Prediction prediction_;
  bool have_prediction_ = false;
  std::string last_error_;
};

}  // namespace yieldtrack::identify_detail
