#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/controller.h>

namespace yieldtrack {
namespace {

void require_positive_gain(double value, const std::string& field) {
  if (!std::isfinite(value) || value <= 0) {
    throw InputError(field, format_number(value), "controller gains must be positive");
  }
}

Eigen::Matrix2d observer_matrix(const ControllerGains& gains) {
  Eigen::Matrix2d l;
  l << -gains.l1, 1.0, -gains.l2, 0.0;
  return l;
}

Eigen::Vector2d observer_input(const ControllerGains& gains, double log_error, double ff,
                               double dilution) {
  return {gains.l1 * log_error + ff - dilution, gains.l2 * log_error};
}

}  // namespace

void validate_controller(const ControllerOptions& options) {
  require_positive_gain(options.gains.gamma, "controller.gamma");
  require_positive_gain(options.gains.l1, "controller.observer_gains[0]");
  require_positive_gain(options.gains.l2, "controller.observer_gains[1]");
  if (!options.observer_initial.allFinite()) {
    throw InputError("controller.observer_initial", "", "must be two finite numbers");
  }
  if (!std::isfinite(options.sample_period) || options.sample_period < 0) {
    throw InputError("controller.sample_period", format_number(options.sample_period),
                     "must be >= 0 (0 = continuous time)");
  }
}

double feedforward(const YieldReference& reference, double t) {
  return -reference.log_derivative(t);
}

double dilution_command(const ControllerGains& gains, const DilutionBounds& bounds, double ff,
                        double z2, double log_error) {
  return std::clamp(ff + z2 + gains.gamma * log_error, bounds.min, bounds.max);
}

Eigen::Vector2d observer_derivative(const ControllerGains& gains, const Eigen::Vector2d& z,
                                    double log_error, double ff, double dilution) {
  return observer_matrix(gains) * z + observer_input(gains, log_error, ff, dilution);
}

Eigen::Vector2d DiscreteObserver::step(const ControllerGains& gains, const Eigen::Vector2d& z,
                                       double log_error, double ff, double dilution) const {
  return phi * z + gamma * observer_input(gains, log_error, ff, dilution);
}

DiscreteObserver discretise_observer(const ControllerGains& gains, double period) {
  // exp([[L, I], [0, 0]] T) = [[e^{LT}, int_0^T e^{Ls} ds], [0, I]].
  Eigen::Matrix4d augmented = Eigen::Matrix4d::Zero();
  augmented.topLeftCorner<2, 2>() = observer_matrix(gains) * period;
  augmented.topRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * period;
  Eigen::Matrix4d e = augmented.exp();
  return {e.topLeftCorner<2, 2>(), e.topRightCorner<2, 2>()};
}

}  // namespace yieldtrack
