// Interval arithmetic with outward rounding (the contract is in interval.h): +, -, *, / and sqrt
// round each bound by the sign of the exact rounding error, the C library functions are
// evaluated at the ends of monotone pieces and widened by kLibmUlps ulps, and an operation that
// may be undefined somewhere on its arguments gives entire().
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>

#include <yieldtrack/model/interval.h>

namespace yieldtrack {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;  // below pi by less than one ulp
// pi and pi / 2 rounded up: one ulp above the nearest doubles, which are below.
constexpr double kPiUp = kPi + 0x1p-51;
constexpr double kHalfPiUp = kPiUp / 2;
// Below this magnitude the error of a product, quotient or square root could be a nonzero number
// that underflows to 0 (above it, the error is a multiple of 2^-1074, so its sign survives); such
// operands are scaled by kScale first, exactly.
constexpr double kTiny = 0x1p-969;
constexpr double kScale = 0x1p128;
// Relative margin on a reduced argument (x - phase) / period: its rounding error is below 4e-16
// times (1 + |reduced|), from the rounded phase and period, the subtraction and the division.
constexpr double kReductionMargin = 1e-14;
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

double widen(double v, double direction) {
  for (int i = 0; i < kLibmUlps; ++i) v = std::nextafter(v, direction);
  return v;
}

// A C library function, its range (the result is clamped to it) and one argument where its
// value is known exactly (so that, e.g., log([1, 2]) >= 0 stays provable).
struct LibmFunction {
  double (*f)(double);
  double range_lo = -kInf;
  double range_hi = kInf;
  double exact_at = kNaN;
  double exact_value = kNaN;
};

double value_down(const LibmFunction& fn, double x) {
  return x == fn.exact_at ? fn.exact_value : widen(fn.f(x), -kInf);
}

double value_up(const LibmFunction& fn, double x) {
  return x == fn.exact_at ? fn.exact_value : widen(fn.f(x), kInf);
}

Interval enclose(const LibmFunction& fn, double lo, double hi, bool defined) {
  return make(std::max(lo, fn.range_lo), std::min(hi, fn.range_hi), defined);  // keep NaN
}

Interval increasing(const LibmFunction& fn, const Interval& x) {
  return enclose(fn, value_down(fn, x.lo), value_up(fn, x.hi), x.defined);
}

Interval decreasing(const LibmFunction& fn, const Interval& x) {
  return enclose(fn, value_down(fn, x.hi), value_up(fn, x.lo), x.defined);
}

constexpr LibmFunction kExp{
    .f = [](double v) { return std::exp(v); }, .range_lo = 0, .exact_at = 0, .exact_value = 1};
constexpr LibmFunction kLog{
    .f = [](double v) { return std::log(v); }, .exact_at = 1, .exact_value = 0};
constexpr LibmFunction kLog2{
    .f = [](double v) { return std::log2(v); }, .exact_at = 1, .exact_value = 0};
constexpr LibmFunction kLog10{
    .f = [](double v) { return std::log10(v); }, .exact_at = 1, .exact_value = 0};
constexpr LibmFunction kSin{.f = [](double v) { return std::sin(v); },
                            .range_lo = -1,
                            .range_hi = 1,
                            .exact_at = 0,
                            .exact_value = 0};
constexpr LibmFunction kCos{.f = [](double v) { return std::cos(v); },
                            .range_lo = -1,
                            .range_hi = 1,
                            .exact_at = 0,
                            .exact_value = 1};
constexpr LibmFunction kTan{
    .f = [](double v) { return std::tan(v); }, .exact_at = 0, .exact_value = 0};
constexpr LibmFunction kAsin{.f = [](double v) { return std::asin(v); },
                             .range_lo = -kHalfPiUp,
                             .range_hi = kHalfPiUp,
                             .exact_at = 0,
                             .exact_value = 0};
constexpr LibmFunction kAcos{.f = [](double v) { return std::acos(v); },
                             .range_lo = 0,
                             .range_hi = kPiUp,
                             .exact_at = 1,
                             .exact_value = 0};
constexpr LibmFunction kAtan{.f = [](double v) { return std::atan(v); },
                             .range_lo = -kHalfPiUp,
                             .range_hi = kHalfPiUp,
                             .exact_at = 0,
                             .exact_value = 0};
constexpr LibmFunction kSinh{
    .f = [](double v) { return std::sinh(v); }, .exact_at = 0, .exact_value = 0};
constexpr LibmFunction kCosh{
    .f = [](double v) { return std::cosh(v); }, .range_lo = 1, .exact_at = 0, .exact_value = 1};
constexpr LibmFunction kTanh{.f = [](double v) { return std::tanh(v); },
                             .range_lo = -1,
                             .range_hi = 1,
                             .exact_at = 0,
                             .exact_value = 0};
constexpr LibmFunction kAsinh{
    .f = [](double v) { return std::asinh(v); }, .exact_at = 0, .exact_value = 0};
constexpr LibmFunction kAcosh{
    .f = [](double v) { return std::acosh(v); }, .range_lo = 0, .exact_at = 1, .exact_value = 0};
constexpr LibmFunction kAtanh{
    .f = [](double v) { return std::atanh(v); }, .exact_at = 0, .exact_value = 0};

// Whether x may contain phase + k period for an integer k; true when unsure (also for
// infinite ends and for |x| so large that the reduction is meaningless).
bool may_contain(const Interval& x, double phase, double period) {
  const double a = (x.lo - phase) / period, b = (x.hi - phase) / period;
  const double margin = kReductionMargin * (1 + std::max(std::abs(a), std::abs(b)));
  return std::ceil(a - margin) <= b + margin;
}

// sin or cos: 1 at max_phase + 2 k pi, -1 at min_phase + 2 k pi, monotone in between.
Interval periodic(const LibmFunction& fn, const Interval& x, double max_phase, double min_phase) {
  if (has_nan(x)) return Interval::entire();
  const double lo = may_contain(x, min_phase, 2 * kPi)
                        ? -1
                        : std::min(value_down(fn, x.lo), value_down(fn, x.hi));
  const double hi =
      may_contain(x, max_phase, 2 * kPi) ? 1 : std::max(value_up(fn, x.lo), value_up(fn, x.hi));
  return enclose(fn, lo, hi, x.defined);
}

// a^n for n >= 1 when every product of the binary powering is exact (then so is a^n).
std::optional<double> exact_power(double a, std::int64_t n) {
  double result = 1, square = a;
  for (;;) {
    if (n % 2 != 0) {
      const Rounded r = product(result, square);
      if (r.error != 0) return std::nullopt;
      result = r.value;
    }
    n /= 2;
    if (n == 0) return result;
    const Rounded s = product(square, square);
    if (s.error != 0) return std::nullopt;
    square = s.value;
  }
}

// a^n for n >= 1, where a^n has the sign of a (for even n the caller passes a = |x| >= 0).
Interval point_power(double a, std::int64_t n) {
  if (const std::optional<double> p = exact_power(a, n)) return {*p, *p};
  const double p = std::pow(a, static_cast<double>(n));
  const double lo = widen(p, -kInf), hi = widen(p, kInf);
  return a >= 0 ? Interval{std::max(lo, 0.0), hi} : Interval{lo, std::min(hi, 0.0)};
}

Interval integer_power(const Interval& x, std::int64_t n) {
  if (n == 0) return {1, 1, x.defined};
  if (n < 0) return Interval::point(1) / integer_power(x, -n);
  const Interval base = n % 2 == 0 ? abs(x) : x;  // x^n increases on it
  return make(point_power(base.lo, n).lo, point_power(base.hi, n).hi, x.defined);
}

// a^b with a > 0, or a = 0 and b > 0: exact for 0^b, 1^b, a^0 and a^1, else widened.
Interval real_power_at(double a, double b) {
  if (b == 1) return {a, a};
  const double p = std::pow(a, b);
  if (a == 0 || a == 1 || b == 0) return {p, p};
  return {std::max(widen(p, -kInf), 0.0), widen(p, kInf)};
}

// atan2 at a point off its cut (y = 0, x <= 0): exactly 0 on the positive x axis, else widened.
Interval atan2_at(double y, double x) {
  if (y == 0 && x > 0) return {0, 0};
  const double t = std::atan2(y, x);
  return {widen(t, -kInf), widen(t, kInf)};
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
    const Interval p = integer_power(x, static_cast<std::int64_t>(y.lo));
    return {p.lo, p.hi, p.defined && y.defined};
  }
  if (!(x.lo > 0 || (x.lo >= 0 && y.lo > 0))) return Interval::entire();
  return corners(x, y, real_power_at);  // x^y is monotone in x and in y there
}

Interval sqrt(const Interval& x) {
  if (!(x.lo >= 0)) return Interval::entire();
  return make(round_down(root(x.lo)), round_up(root(x.hi)), x.defined);
}

Interval exp(const Interval& x) { return increasing(kExp, x); }

Interval log(const Interval& x) { return x.lo > 0 ? increasing(kLog, x) : Interval::entire(); }

Interval log2(const Interval& x) { return x.lo > 0 ? increasing(kLog2, x) : Interval::entire(); }

Interval log10(const Interval& x) { return x.lo > 0 ? increasing(kLog10, x) : Interval::entire(); }

Interval sin(const Interval& x) { return periodic(kSin, x, kPi / 2, -kPi / 2); }

Interval cos(const Interval& x) { return periodic(kCos, x, 0, kPi); }

Interval tan(const Interval& x) {
  return may_contain(x, kPi / 2, kPi) ? Interval::entire() : increasing(kTan, x);
}

Interval asin(const Interval& x) {
  return x.lo >= -1 && x.hi <= 1 ? increasing(kAsin, x) : Interval::entire();
}

Interval acos(const Interval& x) {
  return x.lo >= -1 && x.hi <= 1 ? decreasing(kAcos, x) : Interval::entire();
}

Interval atan(const Interval& x) { return increasing(kAtan, x); }

Interval atan2(const Interval& y, const Interval& x) {
  // Off the cut, atan2 is monotone in x for fixed y (y != 0) or in y for fixed x (x > 0), and
  // the values at the ends are monotone in the other argument: the extremes are at corners.
  // On the cut, [-pi, pi].
  if (has_nan(x) || has_nan(y)) return Interval::entire();
  const bool off_cut = x.lo > 0 || y.lo > 0 || y.hi < 0;
  const Interval r =
      off_cut ? corners(y, x, atan2_at) : Interval{-kInf, kInf, x.defined && y.defined};
  return make(std::max(r.lo, -kPiUp), std::min(r.hi, kPiUp), r.defined);
}

Interval sinh(const Interval& x) { return increasing(kSinh, x); }

Interval cosh(const Interval& x) { return increasing(kCosh, abs(x)); }  // even

Interval tanh(const Interval& x) { return increasing(kTanh, x); }

Interval asinh(const Interval& x) { return increasing(kAsinh, x); }

Interval acosh(const Interval& x) { return x.lo >= 1 ? increasing(kAcosh, x) : Interval::entire(); }

Interval atanh(const Interval& x) {
  return x.lo > -1 && x.hi < 1 ? increasing(kAtanh, x) : Interval::entire();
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
