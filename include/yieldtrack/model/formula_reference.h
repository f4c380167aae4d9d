// A reference given as formulas in t: y(t) and, optionally, y'(t).
//
// Nothing ties two formulas together, so make_formula_reference() checks them:
//   derivative  compared at 401 points of the checked window with a numerical
//               derivative of y (central differences of steps h and h/2,
//               Richardson-extrapolated, error O(h^6); one-sided at t = 0);
//               a difference above 1e-6 (|y'| + |y| / window) is an InputError
//               naming where and by how much. Omitted: y' is that numerical
//               derivative.
//   tail        a declared tail is checked against y, not taken on trust:
//               constant_after T  y(t) = y(T) on [T, 3T + 1] (1e-9 relative),
//               periodic P        y(t + P) = y(t) on [0, P] (1e-9 relative),
//               and then imposed (y(min(t, T)), y(t mod P)), so that the
//               validity check over [0, T] or one period covers every t >= 0.
//               No tail ("unbounded"): the validity check covers a window only
//               and says that membership in Y is not proven (model/validity.h).
//   smoothness  the class Y needs y_ref in C1: where the constant tail begins
//               v' must be 0, and a periodic v' must match at 0 and P;
//               smoothness_defect() reports a jump (numbers, where).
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
  std::string type() const override { return "formula"; }

 private:
  double local_time(double t) const;  // t, min(t, T) or t mod P

  AgeFunction value_, derivative_;
  ReferenceTail tail_;
  std::vector<double> breakpoints_;
};

// Formulas in t (muparser syntax, `pi` and the constants defined); an empty
// `derivative` is computed from `value`. `field` is the JSON path used in
// error messages (field.y, field.derivative, field.tail_time). The window of
// the derivative check is [0, T], one period, or [0, max(tail.time, horizon)].
ReferencePtr make_formula_reference(const std::string& value, const std::string& derivative,
                                    const Constants& constants, ReferenceTail tail,
                                    const std::string& field = "reference", double horizon = 100.0);

// y'(t) from samples of y: central differences of steps h and h/2 with one
// Richardson step (error O(h^6)); forward (direction > 0) or backward
// (direction < 0) one-sided differences of order 4 extrapolated to order 5.
double numerical_derivative(const AgeFunction& y, double t, double h, int direction = 0);

}  // namespace yieldtrack
