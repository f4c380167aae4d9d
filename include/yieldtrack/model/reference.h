// A yield reference y_ref(t) > 0 with its derivative, for t >= 0.
//
// The controller's feedforward is D_FF = -y_ref'/y_ref (D_FF), and the
// validity class Y (ValidYref) is a condition on the log-derivative
// v'(t) = y_ref'(t)/y_ref(t):  D* - D_max < v'(t) < D* - D_min for all t >= 0.
//
// Concrete references (constant, ramp, the paper's periodic and polynomial
// transition, formulas, planned B-splines in ln y) implement this interface.
// What happens after the last interesting time is described by tail(), so
// that a validity check over the infinite interval [0, inf) is possible.
//
// Thread safety: implementations must be immutable after construction, so that one reference may be
// evaluated from many threads at once; every reference of the library is.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace yieldtrack {

class LogDerivativeEnclosure;  // <yieldtrack/model/log_derivative_enclosure.h>

// How a reference behaves beyond its last interesting time.
struct ReferenceTail {
  enum class Kind {
    kConstantAfter,  // y_ref(t) = y_ref(time) for t >= time
    kPeriodic,       // y_ref(t + time) = y_ref(t) for all t >= 0
    kUnbounded,      // no structure known: checks cover [0, time] and say so
  };
  Kind kind = Kind::kUnbounded;
  double time = 0.0;  // the switch time, the period, or the horizon checked
};

class YieldReference {
 public:
  virtual ~YieldReference() = default;

  virtual double value(double t) const = 0;       // y_ref(t) > 0
  virtual double derivative(double t) const = 0;  // y_ref'(t)
  // v'(t) = y_ref'(t) / y_ref(t), the quantity the validity class bounds.
  virtual double log_derivative(double t) const { return derivative(t) / value(t); }
  // {y_ref(t), v'(t)} in one call (what the controller needs at every evaluation); the same
  // numbers as value(t) and log_derivative(t).
  virtual std::pair<double, double> value_and_log_derivative(double t) const {
    return {value(t), log_derivative(t)};
  }

  // Behaviour after the interesting part; see ReferenceTail.
  virtual ReferenceTail tail() const = 0;
  // Times in (0, tail().time) where y_ref' may have a kink (sampling refines there).
  virtual std::vector<double> breakpoints() const { return {}; }
  // Exact bounds [inf, sup] of v' over all t >= 0 when the reference can
  // certify them (a B-spline in ln y: convex hull of derivative coefficients
  // gives valid bounds; the exact extrema are found from the polynomial pieces).
  virtual std::optional<std::pair<double, double>> exact_log_derivative_range() const {
    return std::nullopt;
  }
  // Interval enclosures of v' = y_ref'/y_ref on subintervals of [0, tail().time]
  // (the formula trees of what value() and derivative() compute), from which
  // check_validity() proves the class by branch and bound when the tail is
  // structural; nullptr when the reference has none (a callable: v' can only
  // be sampled, and membership in Y is then not proven).
  virtual std::shared_ptr<const LogDerivativeEnclosure> log_derivative_enclosure() const {
    return nullptr;
  }
  // Empty when y_ref is C1 on t >= 0 (what the class Y needs); otherwise where
  // and by how much y_ref'/y_ref jumps (a degree-1 spline, a spline whose v'
  // is not 0 where the hold begins).
  virtual std::string smoothness_defect() const { return {}; }

  virtual std::string type() const = 0;  // "constant", "ramp", "bspline_log", ...
};

using ReferencePtr = std::shared_ptr<const YieldReference>;

}  // namespace yieldtrack
