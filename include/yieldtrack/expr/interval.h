// Interval arithmetic: for each operation op and intervals X, Y the result
// contains op(x, y) for every x in X and y in Y (an enclosure), so a bound
// found with it is proven, not sampled. Formulas are enclosed with it
// (<yieldtrack/expr/expression.h>): the signs in A1 (k, p, mu >= 0) and A3
// (x0 > 0), breakpoints, derivatives on cells.
//
// Rounding: +, -, *, / and sqrt are rounded outward exactly (the sign of the
// rounding error comes from an error-free transformation: TwoSum, or a fused
// multiply-add for the product, quotient and root), so an exact result such as
// 0 * [1, 2] = [0, 0] stays exact. The elementary functions (exp, log, log2,
// log10, sin ... atanh, x^y, atan2) are evaluated by MPFR at the ends of
// their monotone pieces, rounded down for the lower end and up for the upper
// (MPFR rounds correctly in every direction: a point argument gives an
// interval at most one ulp wide, exact when the value is a double). The
// extrema of sin and cos and the poles of tan are located on x / pi computed
// in 1200 bits with directed rounding, so every one inside x is found.
//
// An operation that may be undefined somewhere on its arguments (log of an
// interval reaching 0 or below, a division by an interval containing 0, a
// pole of tan inside) returns the whole line `entire()` with `defined` false:
// nothing is proven there, and a caller subdivides or gives up.
//
// Thread safety: values and pure functions; safe from any thread (MPFR keeps
// its caches per thread: Debian builds it with thread-local storage, which
// tests/concurrency checks).
#pragma once

namespace yieldtrack {

struct Interval {
  double lo = 0, hi = 0;
  bool defined = true;  // false: the function may be undefined (NaN) somewhere here

  static Interval point(double x) { return {x, x, true}; }
  static Interval entire();  // [-inf, inf], defined = false
  bool contains(double x) const { return lo <= x && x <= hi; }
  bool is_point() const { return lo == hi; }
  // lo and hi finite and defined: the function is finite on the whole interval.
  bool bounded() const;
};

Interval hull(const Interval& x, const Interval& y);

Interval operator+(const Interval& x, const Interval& y);
Interval operator-(const Interval& x, const Interval& y);
Interval operator*(const Interval& x, const Interval& y);
Interval operator/(const Interval& x, const Interval& y);
Interval operator-(const Interval& x);

// x^y as std::pow: for a point integer y every sign of x is allowed (x^2 >= 0
// exactly, x^-1 = 1/x); otherwise x > 0 is needed (x = 0 with y > 0 too).
Interval pow(const Interval& x, const Interval& y);
Interval sqrt(const Interval& x);
Interval exp(const Interval& x);
Interval log(const Interval& x);  // natural logarithm (the formulas' log and ln)
Interval log2(const Interval& x);
Interval log10(const Interval& x);
Interval sin(const Interval& x);
Interval cos(const Interval& x);
Interval tan(const Interval& x);
Interval asin(const Interval& x);
Interval acos(const Interval& x);
Interval atan(const Interval& x);
Interval atan2(const Interval& y, const Interval& x);
Interval sinh(const Interval& x);
Interval cosh(const Interval& x);
Interval tanh(const Interval& x);
Interval asinh(const Interval& x);
Interval acosh(const Interval& x);
Interval atanh(const Interval& x);
Interval abs(const Interval& x);
Interval sign(const Interval& x);  // -1, 0 or 1
Interval rint(const Interval& x);  // floor(x + 0.5), the formulas' rint
Interval min(const Interval& x, const Interval& y);
Interval max(const Interval& x, const Interval& y);

// Comparisons and logic give 0 or 1: [1, 1] when true for all arguments,
// [0, 0] when false for all, [0, 1] when it depends (the formulas' <, <=,
// ..., &&, ||; a nonzero value is true).
enum class Comparison { less, less_equal, greater, greater_equal, equal, not_equal };
Interval compare(const Interval& x, const Interval& y, Comparison c);
Interval logical_and(const Interval& x, const Interval& y);
Interval logical_or(const Interval& x, const Interval& y);

}  // namespace yieldtrack
