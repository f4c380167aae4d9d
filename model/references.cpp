#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/polynomial_roots.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/log_derivative_enclosure.h>
#include <yieldtrack/model/references.h>

namespace yieldtrack {
namespace {

double require_positive_parameter(double value, const std::string& field) {
  if (!std::isfinite(value) || value <= 0) {
    throw InputError(field, format_number(value), "must be a positive number");
  }
  return value;
}

// y = y0 + (yD - y0) s^3 (10 - 15 s + 6 s^2), s = t/tD clamped to [0, 1]    (yref_tran)
inline double transition_value(double from, double to, double duration, double t) {
  double s = std::clamp(t / duration, 0.0, 1.0);
  double s3 = s * s * s;
  return from + (to - from) * s3 * (10.0 - 15.0 * s + 6.0 * s * s);
}
inline double transition_derivative(double from, double to, double duration, double t) {
  if (t <= 0 || t >= duration) return 0.0;
  double s = t / duration;
  return (to - from) * 30.0 * s * s * (1.0 - s) * (1.0 - s) / duration;
}

}  // namespace

ConstantReference::ConstantReference(double value)
    : value_(require_positive_parameter(value, "value")) {}
double ConstantReference::value(double) const { return value_; }
double ConstantReference::derivative(double) const { return 0.0; }
std::optional<std::pair<double, double>> ConstantReference::exact_log_derivative_range() const {
  return std::make_pair(0.0, 0.0);
}

RampReference::RampReference(double offset, double slope)
    : offset_(require_positive_parameter(offset, "offset")), slope_(slope) {
  if (!std::isfinite(slope) || slope < 0) {
    throw InputError("slope", format_number(slope),
                     "must be >= 0 (a falling ramp becomes non-positive)");
  }
}
double RampReference::value(double t) const { return offset_ + slope_ * t; }
double RampReference::derivative(double) const { return slope_; }
std::optional<std::pair<double, double>> RampReference::exact_log_derivative_range() const {
  return std::make_pair(0.0, slope_ / offset_);
}

PaperPeriodicReference::PaperPeriodicReference(double mean, double amplitude, double omega)
    : mean_(mean), amplitude_(amplitude), omega_(require_positive_parameter(omega, "omega")) {
  if (!std::isfinite(mean) || !std::isfinite(amplitude) || mean <= std::abs(amplitude)) {
    throw InputError("mean", format_number(mean),
                     "must exceed |amplitude| = " + format_number(std::abs(amplitude)) +
                         " so that the reference stays positive");
  }
  const AgeFunction y = AgeFunction::formula(
      "mean + amplitude*sin(omega*t + sin(omega*t))",
      {{"mean", mean}, {"amplitude", amplitude}, {"omega", omega}}, "reference", "t");
  enclosure_ = std::make_shared<const LogDerivativeEnclosure>(
      *LogDerivativeEnclosure::of(y, *y.derivative()));
}
double PaperPeriodicReference::value(double t) const {
  double w = omega_ * t;
  return mean_ + amplitude_ * std::sin(w + std::sin(w));
}
double PaperPeriodicReference::derivative(double t) const {
  double w = omega_ * t;
  return amplitude_ * std::cos(w + std::sin(w)) * omega_ * (1.0 + std::cos(w));
}
ReferenceTail PaperPeriodicReference::tail() const {
  return {ReferenceTail::Kind::kPeriodic, 2.0 * std::numbers::pi / omega_};
}

PolynomialTransitionReference::PolynomialTransitionReference(double from, double to,
                                                             double duration)
    : from_(require_positive_parameter(from, "from")),
      to_(require_positive_parameter(to, "to")),
      duration_(require_positive_parameter(duration, "duration")) {}
double PolynomialTransitionReference::value(double t) const {
  return transition_value(from_, to_, duration_, t);
}
double PolynomialTransitionReference::derivative(double t) const {
  return transition_derivative(from_, to_, duration_, t);
}
std::pair<double, double> PolynomialTransitionReference::value_and_log_derivative(double t) const {
  double y = transition_value(from_, to_, duration_, t);
  return {y, transition_derivative(from_, to_, duration_, t) / y};
}

// In s = t/tD: P(s) = y0 + d (10 s^3 - 15 s^4 + 6 s^5), d = yD - y0,
// P' = 30 d s^2 (1 - s)^2, P'' = 60 d s (1 - s)(1 - 2 s), v' = P'/(tD P).
// v' = 0 at both ends and after tD; inside, its extrema are the roots of
//   P'' P - P'^2 = s (1 - s) r(s),  r = 60 d (1 - 2 s) P - 900 d^2 s^3 (1 - s)^3,
// a polynomial of degree 6.
std::optional<std::pair<double, double>> PolynomialTransitionReference::exact_log_derivative_range()
    const {
  const double d = to_ - from_;
  const Eigen::VectorXd P = (Eigen::VectorXd(6) << from_, 0, 0, 10 * d, -15 * d, 6 * d).finished();
  Eigen::VectorXd r = Eigen::VectorXd::Zero(7);
  r.head(6) += 60 * d * P;
  r.tail(6) -= 120 * d * P;
  r.segment(3, 4) -= 900 * d * d * Eigen::Vector4d(1, -3, 3, -1);
  double lo = 0.0, hi = 0.0;
  for (double s : unit_interval_roots(r)) {
    const double v = derivative(s * duration_) / value(s * duration_);
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  return std::make_pair(lo, hi);
}

}  // namespace yieldtrack
