// minimise and jacobian_covariance for the identification library: forward to
// the module libyieldtrack_ceres.so, loaded at the first fit
// (model/module_loader.h), so that programs load Ceres only when they fit.
#include "identify/least_squares.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/module_loader.h>

namespace yieldtrack::identify_detail {

LeastSquaresResult minimise(const LeastSquaresProblem& problem, const Eigen::VectorXd& start,
                            const std::vector<bool>& free) {
  using Entry = void (*)(const LeastSquaresProblem*, const Eigen::VectorXd*,
                         const std::vector<bool>*, LeastSquaresResult*, std::string*);
  static const Entry entry =
      reinterpret_cast<Entry>(module_symbol("yieldtrack_ceres", "yieldtrack_ceres_minimise"));
  LeastSquaresResult result;
  std::string error;
  entry(&problem, &start, &free, &result, &error);
  if (!error.empty()) throw NumericalError("least squares (Ceres): " + error);
  return result;
}

JacobianCovariance jacobian_covariance(const LeastSquaresProblem& problem,
                                       const Eigen::VectorXd& theta) {
  using Entry = void (*)(const LeastSquaresProblem*, const Eigen::VectorXd*, JacobianCovariance*,
                         std::string*);
  static const Entry entry =
      reinterpret_cast<Entry>(module_symbol("yieldtrack_ceres", "yieldtrack_ceres_covariance"));
  JacobianCovariance result;
  std::string error;
  entry(&problem, &theta, &result, &error);
  if (!error.empty()) throw NumericalError("covariance (Ceres): " + error);
  return result;
}

}  // namespace yieldtrack::identify_detail
