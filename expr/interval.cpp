// Interval arithmetic with outward rounding (the contract is in interval.h): +, -, *, / and sqrt
// round each bound by the sign of the exact rounding error, the elementary functions are
// evaluated by MPFR, rounded down and up, at the ends of monotone pieces, and an operation that
// may be undefined somewhere on its arguments gives entire().
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "expr/mpfr_caches.h"
#include <yieldtrack/expr/interval.h>

namespace yieldtrack {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Below this magnitude the error of a product, quotient or square root could be a nonzero number
// that underflows to 0 (above it, the error is a multiple of 2^-1074, so its sign survives); such
// operands are scaled by kScale first, exactly.
constexpr double kTiny = 0x1p-969;
constexpr double kScale = 0x1p128;
// Bits of the bounds of x / pi that decide whether x holds an extremum or a pole of sin, cos, tan.
constexpr mpfr_prec_t kReductionBits = 1200;
// A point integer exponent up to this magnitude takes the integer power (every sign of x).
constexpr double kMaxIntegerExponent = 0x1p31;

// A result rounded to nearest and a number with the sign of (exact - value): 0 when the value
// is exact, NaN when only |exact - value| <= 1 ulp is known (an overflowed sum).
struct Rounded {
  double value;
  double error;
};

double round_down(Rounded r) { return r.error >= 0 ? r.value : std::nextafter(r.value, -kInf); }
double round_up(Rounded r) { return r.error <= 0 ? r.value : std::nextafter(r.value, kInf); }

// TwoSum (Knuth); an overflowed intermediate makes the error non-finite, then it is unknown.
Rounded sum(double a, double b) {
  const double s = a + b;
  if (!std::isfinite(a) || !std::isfinite(b)) return {s, 0};  // exact, or NaN for inf - inf
  const double bb = s - a;
  const double error = (a - (s - bb)) + (b - bb);
  return {s, std::isfinite(error) ? error : kNaN};
}

// The sign of a * b, for a product that underflows to 0.
double underflow_sign(double a, double b) { return (a > 0) == (b > 0) ? 1 : -1; }

Rounded product(double a, double b) {
  const double p = a * b;
  if (!std::isfinite(a) || !std::isfinite(b) || a == 0 || b == 0) return {p, 0};  // 0 * inf: NaN
  if (p == 0) return {p, underflow_sign(a, b)};
  if (std::abs(p) < kTiny) {  // the smaller factor is below 2^-484: scale it, and p
    (std::abs(a) < std::abs(b) ? a : b) *= kScale;
    return {p, std::fma(a, b, -p * kScale)};
  }
  return {p, std::fma(a, b, -p)};  // -inf when a * b overflows to +inf, +inf for -inf
}

Rounded quotient(double a, double b) {  // b != 0
  const double q = a / b;
  if (!std::isfinite(a) || !std::isfinite(b) || a == 0) return {q, 0};  // inf / inf: NaN
  if (q == 0) return {q, underflow_sign(a, b)};
  if (std::abs(a) < kTiny) {  // then |b| < 2^106 (else q = 0): a / b and q stay the same
    a *= kScale;
    b *= kScale;
  }
  const double r = std::fma(-q, b, a);  // a - q b, so a / b - q has the sign of r / b
  return {q, b > 0 ? r : -r};
}

Rounded root(double a) {  // a >= 0
  const double r = std::sqrt(a);
  if (a == 0 || !std::isfinite(a)) return {r, 0};
  if (a < kTiny) {  // sqrt(a kScale^2) = r kScale exactly (r is far above the subnormals)
    const double scaled = r * kScale;
    return {r, std::fma(-scaled, scaled, a * kScale * kScale)};
  }
  return {r, std::fma(-r, r, a)};  // a - r^2 has the sign of sqrt(a) - r
}

template <Rounded (*op)(double, double)>
Interval rounded(double a, double b) {
  const Rounded r = op(a, b);
  return {round_down(r), round_up(r)};
}

bool has_nan(const Interval& x) { return std::isnan(x.lo) || std::isnan(x.hi); }

// The result [lo, hi]; a NaN bound (inf - inf, 0 * inf, a NaN argument) makes it entire().
Interval make(double lo, double hi, bool defined) {
  if (std::isnan(lo) || std::isnan(hi)) return Interval::entire();
  return {lo, hi, defined};
}

// The enclosure over x by y of an operation monotone in each argument separately, so that its
// extremes are at the corners; `at` encloses the operation at one point.
Interval corners(const Interval& x, const Interval& y, Interval (*at)(double, double)) {
  Interval result{kInf, -kInf, x.defined && y.defined};
  for (const double a : {x.lo, x.hi}) {
    for (const double b : {y.lo, y.hi}) {
      const Interval c = at(a, b);
      if (has_nan(c)) return Interval::entire();
      result.lo = std::min(result.lo, c.lo);
      result.hi = std::max(result.hi, c.hi);
    }
  }
  return result;
}

// f(x) rounded toward -inf (MPFR_RNDD) or +inf (MPFR_RNDU), as a double: MPFR rounds the exact
// value once into 53 bits in that direction (its exponent range is wider than a double's), and
// the conversion to a double rounds in the same direction (exact unless subnormal).
using MpfrUnary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);

double directed(MpfrUnary f, double x, mpfr_rnd_t direction) {
  expr_detail::free_mpfr_caches_at_thread_exit();
  MPFR_DECL_INIT(argument, 53);
  MPFR_DECL_INIT(result, 53);
  mpfr_set_d(argument, x, MPFR_RNDN);  // exact
  f(result, argument, direction);
  return mpfr_get_d(result, direction);
}

double down(MpfrUnary f, double x) { return directed(f, x, MPFR_RNDD); }
double up(MpfrUnary f, double x) { return directed(f, x, MPFR_RNDU); }

Interval increasing(MpfrUnary f, const Interval& x) {
  if (has_nan(x)) return Interval::entire();
  return make(down(f, x.lo), up(f, x.hi), x.defined);
}

Interval decreasing(MpfrUnary f, const Interval& x) {
  if (has_nan(x)) return Interval::entire();
  return make(down(f, x.hi), up(f, x.lo), x.defined);
}

// pi rounded up.
double pi_up() {
  expr_detail::free_mpfr_caches_at_thread_exit();
  MPFR_DECL_INIT(pi, 53);
  mpfr_const_pi(pi, MPFR_RNDU);
  return mpfr_get_d(pi, MPFR_RNDU);
}

// Whether x may contain pi (phase + period k) for an integer k (phase and period in units of
// pi: 0.5 and 2 are the maxima of sin). Decided on bounds of x / pi computed in kReductionBits
// bits, each rounding towards the side that widens the test, so it is true whenever x contains
// such a point (and for infinite ends); |x| < 2^1024 keeps more than 150 fraction bits of x / pi.
bool may_contain(const Interval& x, double phase, double period) {
  if (!std::isfinite(x.lo) || !std::isfinite(x.hi)) return true;
  expr_detail::free_mpfr_caches_at_thread_exit();
  MPFR_DECL_INIT(pi_down, kReductionBits);
  MPFR_DECL_INIT(pi_up, kReductionBits);
  mpfr_const_pi(pi_down, MPFR_RNDD);
  mpfr_const_pi(pi_up, MPFR_RNDU);
  MPFR_DECL_INIT(first, kReductionBits);  // <= (lo / pi - phase) / period
  MPFR_DECL_INIT(last, kReductionBits);   // >= (hi / pi - phase) / period
  mpfr_set_d(first, x.lo, MPFR_RNDN);
  mpfr_div(first, first, x.lo >= 0 ? pi_up : pi_down, MPFR_RNDD);
  mpfr_sub_d(first, first, phase, MPFR_RNDD);
  mpfr_div_d(first, first, period, MPFR_RNDD);
  mpfr_set_d(last, x.hi, MPFR_RNDN);
  mpfr_div(last, last, x.hi >= 0 ? pi_down : pi_up, MPFR_RNDU);
  mpfr_sub_d(last, last, phase, MPFR_RNDU);
  mpfr_div_d(last, last, period, MPFR_RNDU);
  mpfr_ceil(first, first);  // the least integer k that may qualify (exact in these bits)
  return mpfr_lessequal_p(first, last) != 0;
}

// sin or cos: 1 at pi (max_phase + 2 k), -1 at pi (min_phase + 2 k), monotone in between.
Interval periodic(MpfrUnary f, const Interval& x, double max_phase, double min_phase) {
  if (has_nan(x)) return Interval::entire();
  const double lo = may_contain(x, min_phase, 2) ? -1 : std::min(down(f, x.lo), down(f, x.hi));
  const double hi = may_contain(x, max_phase, 2) ? 1 : std::max(up(f, x.lo), up(f, x.hi));
  return make(lo, hi, x.defined);
}

// a^n, n an integer, rounded down and up by MPFR (exact when a^n is a double).
Interval point_power(double a, long n) {
  expr_detail::free_mpfr_caches_at_thread_exit();
  MPFR_DECL_INIT(base, 53);
  MPFR_DECL_INIT(result, 53);
  mpfr_set_d(base, a, MPFR_RNDN);
  mpfr_pow_si(result, base, n, MPFR_RNDD);
  const double lo = mpfr_get_d(result, MPFR_RNDD);
  mpfr_pow_si(result, base, n, MPFR_RNDU);
  return {lo, mpfr_get_d(result, MPFR_RNDU)};
}

Interval integer_power(const Interval& x, long n) {
  if (n == 0) return {1, 1, x.defined};
  if (n < 0) return Interval::point(1) / integer_power(x, -n);
  const Interval base = n % 2 == 0 ? abs(x) : x;  // x^n increases on it
  return make(point_power(base.lo, n).lo, point_power(base.hi, n).hi, x.defined);
}

// A function of two doubles rounded down and up by MPFR.
using MpfrBinary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);

template <MpfrBinary f>
Interval binary_at(double a, double b) {
  MPFR_DECL_INIT(first, 53);
  MPFR_DECL_INIT(second, 53);
  MPFR_DECL_INIT(result, 53);
  mpfr_set_d(first, a, MPFR_RNDN);
  mpfr_set_d(second, b, MPFR_RNDN);
  f(result, first, second, MPFR_RNDD);
  const double lo = mpfr_get_d(result, MPFR_RNDD);
  f(result, first, second, MPFR_RNDU);
  return {lo, mpfr_get_d(result, MPFR_RNDU)};
}

double sgn(double v) { return std::isnan(v) ? v : (v > 0) - (v < 0); }

Interval truth(bool certainly_true, bool certainly_false, bool defined) {
  if (!defined) return {0, 1, false};
  if (certainly_true) return {1, 1};
  return certainly_false ? Interval{0, 0} : Interval{0, 1};
}

bool disjoint(const Interval& x, const Interval& y) { return x.hi < y.lo || y.hi < x.lo; }

bool same_point(const Interval& x, const Interval& y) {
  return x.is_point() && y.is_point() && x.lo == y.lo;
}

bool certainly_true(const Interval& x) { return !x.contains(0); }
bool certainly_false(const Interval& x) { return x.lo == 0 && x.hi == 0; }

bool both_defined(const Interval& x, const Interval& y) {
  return x.defined && y.defined && !has_nan(x) && !has_nan(y);
}

}  // namespace

Interval Interval::entire() { return {-kInf, kInf, false}; }

bool Interval::bounded() const { return defined && std::isfinite(lo) && std::isfinite(hi); }

Interval hull(const Interval& x, const Interval& y) {
  if (has_nan(x) || has_nan(y)) return Interval::entire();
  return {std::min(x.lo, y.lo), std::max(x.hi, y.hi), x.defined && y.defined};
}

Interval operator+(const Interval& x, const Interval& y) {
  return make(round_down(sum(x.lo, y.lo)), round_up(sum(x.hi, y.hi)), x.defined && y.defined);
}

Interval operator-(const Interval& x, const Interval& y) { return x + -y; }

Interval operator*(const Interval& x, const Interval& y) { return corners(x, y, rounded<product>); }

Interval operator/(const Interval& x, const Interval& y) {
  if (!(y.lo > 0 || y.hi < 0)) return Interval::entire();  // 0 in y (or NaN)
  return corners(x, y, rounded<quotient>);
}

Interval operator-(const Interval& x) { return {-x.hi, -x.lo, x.defined}; }

Interval pow(const Interval& x, const Interval& y) {
  if (y.is_point() && std::trunc(y.lo) == y.lo && std::abs(y.lo) <= kMaxIntegerExponent) {
    const Interval p = integer_power(x, static_cast<long>(y.lo));
    return {p.lo, p.hi, p.defined && y.defined};
  }
  if (!(x.lo > 0 || (x.lo >= 0 && y.lo > 0))) return Interval::entire();
  return corners(x, y, binary_at<mpfr_pow>);  // x^y is monotone in x and in y there
}

Interval sqrt(const Interval& x) {
  if (!(x.lo >= 0)) return Interval::entire();
  return make(round_down(root(x.lo)), round_up(root(x.hi)), x.defined);
}

Interval exp(const Interval& x) { return increasing(mpfr_exp, x); }

Interval log(const Interval& x) { return x.lo > 0 ? increasing(mpfr_log, x) : Interval::entire(); }

Interval log2(const Interval& x) {
  return x.lo > 0 ? increasing(mpfr_log2, x) : Interval::entire();
}

Interval log10(const Interval& x) {
  return x.lo > 0 ? increasing(mpfr_log10, x) : Interval::entire();
}

Interval sin(const Interval& x) { return periodic(mpfr_sin, x, 0.5, 1.5); }

Interval cos(const Interval& x) { return periodic(mpfr_cos, x, 0, 1); }

Interval tan(const Interval& x) {
  return may_contain(x, 0.5, 1) ? Interval::entire() : increasing(mpfr_tan, x);
}

Interval asin(const Interval& x) {
  return x.lo >= -1 && x.hi <= 1 ? increasing(mpfr_asin, x) : Interval::entire();
}

Interval acos(const Interval& x) {
  return x.lo >= -1 && x.hi <= 1 ? decreasing(mpfr_acos, x) : Interval::entire();
}

Interval atan(const Interval& x) { return increasing(mpfr_atan, x); }

Interval atan2(const Interval& y, const Interval& x) {
  // Off the cut, atan2 is monotone in x for fixed y (y != 0) or in y for fixed x (x > 0), and
  // the values at the ends are monotone in the other argument: the extremes are at corners.
  // On the cut, [-pi, pi].
  if (has_nan(x) || has_nan(y)) return Interval::entire();
  const bool off_cut = x.lo > 0 || y.lo > 0 || y.hi < 0;
  const Interval r = off_cut ? corners(y, x, binary_at<mpfr_atan2>)
                             : Interval{-pi_up(), pi_up(), x.defined && y.defined};
  return r;
}

Interval sinh(const Interval& x) { return increasing(mpfr_sinh, x); }

Interval cosh(const Interval& x) { return increasing(mpfr_cosh, abs(x)); }  // even

Interval tanh(const Interval& x) { return increasing(mpfr_tanh, x); }

Interval asinh(const Interval& x) { return increasing(mpfr_asinh, x); }

Interval acosh(const Interval& x) {
  return x.lo >= 1 ? increasing(mpfr_acosh, x) : Interval::entire();
}

Interval atanh(const Interval& x) {
  return x.lo > -1 && x.hi < 1 ? increasing(mpfr_atanh, x) : Interval::entire();
}

Interval abs(const Interval& x) {
  if (has_nan(x)) return Interval::entire();
  if (x.lo >= 0) return x;
  if (x.hi <= 0) return -x;
  return {0, std::max(-x.lo, x.hi), x.defined};
}

Interval sign(const Interval& x) { return make(sgn(x.lo), sgn(x.hi), x.defined); }

Interval rint(const Interval& x) {
  return make(std::floor(round_down(sum(x.lo, 0.5))), std::floor(round_up(sum(x.hi, 0.5))),
              x.defined);
}

Interval min(const Interval& x, const Interval& y) {
  if (has_nan(x) || has_nan(y)) return Interval::entire();
  return {std::min(x.lo, y.lo), std::min(x.hi, y.hi), x.defined && y.defined};
}

Interval max(const Interval& x, const Interval& y) {
  if (has_nan(x) || has_nan(y)) return Interval::entire();
  return {std::max(x.lo, y.lo), std::max(x.hi, y.hi), x.defined && y.defined};
}

Interval compare(const Interval& x, const Interval& y, Comparison c) {
  const bool defined = both_defined(x, y);
  switch (c) {
    case Comparison::less:
      return truth(x.hi < y.lo, x.lo >= y.hi, defined);
    case Comparison::less_equal:
      return truth(x.hi <= y.lo, x.lo > y.hi, defined);
    case Comparison::greater:
      return compare(y, x, Comparison::less);
    case Comparison::greater_equal:
      return compare(y, x, Comparison::less_equal);
    case Comparison::equal:
      return truth(same_point(x, y), disjoint(x, y), defined);
    case Comparison::not_equal:
      return truth(disjoint(x, y), same_point(x, y), defined);
  }
  return truth(false, false, false);
}

Interval logical_and(const Interval& x, const Interval& y) {
  return truth(certainly_true(x) && certainly_true(y), certainly_false(x) || certainly_false(y),
               both_defined(x, y));
}

Interval logical_or(const Interval& x, const Interval& y) {
  return truth(certainly_true(x) || certainly_true(y), certainly_false(x) && certainly_false(y),
               both_defined(x, y));
}

}  // namespace yieldtrack
