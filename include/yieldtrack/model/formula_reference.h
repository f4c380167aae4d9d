// A reference given as formulas in t: y(t) and, optionally, y'(t).
//
// y' is the derivative tree of y's formula (<yieldtrack/expr/expression.h>:
// symbolic, exact but for rounding; one-sided where y is not smooth), so
// make_formula_reference() needs no derivative and checks a given one:
//   derivative  compared at 401 points of the checked window with the tree's;
//               a difference above 1e-6 (|y'| + |y| / window) is an InputError
//               naming where and by how much.
//   tail        a declared tail is checked against y, not taken on trust:
//               constant_after T  y(t) = y(T) on [T, 3T + 1] (1e-9 relative),
//               periodic P        y(t + P) = y(t) on [0, P] (1e-9 relative),
//               and then imposed (y(min(t, T)), y(t mod P)), so that the
//               validity check over [0, T] or one period covers every t >= 0.
//               No tail ("unbounded"): the validity check covers a window only
//               and says that membership in Y is not proven (model/validity.h).
//   smoothness  the class Y needs y_ref in C1: where the constant tail begins
//               v' must be 0, and a periodic v' must match at 0 and P (both
//               to 1e-6 relative), and neither y nor y' may jump inside the
//               domain (a jump proven by the tree's breakpoints);
//               smoothness_defect() reports a jump (numbers, where).
//   enclosure   log_derivative_enclosure() encloses y'/y from the trees of y
//               and y' (model/log_derivative_enclosure.h); none when they are
//               callables without enclosures (sampled references).
// Immutable after construction: safe to share between threads.
#pragma once

#include <string>
#include <vector>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/reference.h>

namespace yieldtrack {

class FormulaReference : public YieldReference {
 public:
  // `value` and `derivative` are functions of t; `tail` is imposed beyond its time.
  FormulaReference(AgeFunction value, AgeFunction derivative, ReferenceTail tail,
                   std::vector<double> breakpoints = {});
  double value(double t) const override;
  double derivative(double t) const override;
  ReferenceTail tail() const override { return tail_; }
  std::vector<double> breakpoints() const override { return breakpoints_; }
  std::string smoothness_defect() const override;
  std::shared_ptr<const LogDerivativeEnclosure> log_derivative_enclosure() const override {
    return enclosure_;
  }
  std::string type() const override { return "formula"; }

 private:
  double local_time(double t) const;  // t, min(t, T) or t mod P

  AgeFunction value_, derivative_;
  ReferenceTail tail_;
  std::vector<double> breakpoints_;
  std::shared_ptr<const LogDerivativeEnclosure> enclosure_;  // nullptr for callables
};

// Formulas in t (the formula language, `pi` and the constants defined); an
// empty `derivative` is the derivative tree of `value`. `field` is the JSON path used in
// error messages (field.y, field.derivative, field.tail_time). The window of
// the derivative check is [0, T], one period, or [0, max(tail.time, horizon)].
ReferencePtr make_formula_reference(const std::string& value, const std::string& derivative,
                                    const Constants& constants, ReferenceTail tail,
                                    const std::string& field = "reference", double horizon = 100.0);

}  // namespace yieldtrack
