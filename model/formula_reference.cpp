// Formula references: the derivative checked against y, the declared tail
// checked against y and then imposed, the C1 junction of the tail
// (model/formula_reference.h).
#include <algorithm>
#include <cmath>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/formula_reference.h>
#include <yieldtrack/model/log_derivative_enclosure.h>
#include <yieldtrack/model/number_text.h>

namespace yieldtrack {
namespace {

constexpr int kCheckPoints = 400;  // derivative and tail checks: kCheckPoints + 1 points
constexpr double kDerivativeTolerance = 1e-6;  // relative to |y'| + |y| / window
constexpr double kTailTolerance = 1e-9;        // relative to max |y|

// Length of the interval the formulas are checked on.
double window_of(const ReferenceTail& tail, double horizon) {
  if (tail.kind == ReferenceTail::Kind::kUnbounded) return std::max(tail.time, horizon);
  return tail.time;
}

// The given derivative against the tree's (`exact`), at the check points.
void check_derivative(const AgeFunction& y, const AgeFunction& exact, const AgeFunction& dy,
                      double window, const std::string& field, const std::string& text) {
  double worst = 0, worst_t = 0, worst_given = 0, worst_numeric = 0;
  for (int i = 0; i <= kCheckPoints; ++i) {
    const double t = window * i / kCheckPoints;
    const double numeric = exact(t);
    const double given = dy(t);
    const double scale = std::abs(numeric) + std::abs(y(t)) / std::max(window, 1e-300);
    const double excess = std::abs(given - numeric) / scale;
    if (!(excess <= worst))
      worst = excess, worst_t = t, worst_given = given, worst_numeric = numeric;
  }
  if (worst > kDerivativeTolerance || !std::isfinite(worst))
    throw InputError(
        field, "\"" + text + "\"",
        "must be the derivative of y: at t = " + significant(worst_t) + " it gives " +
            significant(worst_given) + " but y changes at the rate " + significant(worst_numeric) +
            " (difference " + significant(std::abs(worst_given - worst_numeric)) + "; checked at " +
            std::to_string(kCheckPoints + 1) + " points of [0, " + significant(window) +
            "] to 1e-6 relative); omit \"derivative\" to "
            "have it computed from y");
}

// The largest |y(t) - y(expected(t))| over the check points of [lo, hi].
template <class Expected>
void check_tail_samples(const AgeFunction& y, double lo, double hi, Expected expected,
                        const std::string& field, const std::string& value,
                        const std::string& rule) {
  double scale = 0, worst = 0, worst_t = lo;
  for (int i = 0; i <= kCheckPoints; ++i)
    scale = std::max(scale, std::abs(y(lo + (hi - lo) * i / kCheckPoints)));
  for (int i = 0; i <= kCheckPoints; ++i) {
    const double t = lo + (hi - lo) * i / kCheckPoints;
    const double difference = std::abs(y(t) - y(expected(t)));
    if (!(difference <= worst)) worst = difference, worst_t = t;
  }
  if (!(worst <= kTailTolerance * scale))
    throw InputError(field, value,
                     rule + ": at t = " + significant(worst_t) + " y differs by " +
                         significant(worst) + " (checked at " + std::to_string(kCheckPoints + 1) +
                         " points of [" + significant(lo) + ", " + significant(hi) +
                         "] to 1e-9 relative)");
}

void check_tail(const AgeFunction& y, const ReferenceTail& tail, const std::string& field) {
  const std::string where = field + ".tail_time";
  const double T = tail.time;
  if (tail.kind == ReferenceTail::Kind::kConstantAfter) {
    if (!(T >= 0) || !std::isfinite(T))
      throw InputError(where, format_number(T), "a constant_after tail needs a finite time >= 0");
    check_tail_samples(
        y, T, 3 * T + 1, [T](double) { return T; }, where, format_number(T),
        "the declared tail constant_after does not hold: y(t) must equal y(" + significant(T) +
            ") for t >= " + significant(T) + " (write the formula with min(t, " + significant(T) +
            "))");
  } else if (tail.kind == ReferenceTail::Kind::kPeriodic) {
    if (!(T > 0) || !std::isfinite(T))
      throw InputError(where, format_number(T), "a periodic tail needs a finite period > 0");
    check_tail_samples(
        y, T, 2 * T, [T](double t) { return t - T; }, where, format_number(T),
        "the declared tail periodic does not hold: y(t + " + significant(T) + ") must equal y(t)");
  }
}

}  // namespace

FormulaReference::FormulaReference(AgeFunction value, AgeFunction derivative, ReferenceTail tail,
                                   std::vector<double> breakpoints)
    : value_(std::move(value)),
      derivative_(std::move(derivative)),
      tail_(tail),
      breakpoints_(std::move(breakpoints)) {
  if (auto enclosure = LogDerivativeEnclosure::of(value_, derivative_))
    enclosure_ = std::make_shared<const LogDerivativeEnclosure>(std::move(*enclosure));
}

double FormulaReference::local_time(double t) const {
  if (tail_.kind == ReferenceTail::Kind::kConstantAfter) return std::min(t, tail_.time);
  if (tail_.kind == ReferenceTail::Kind::kPeriodic && t >= tail_.time)
    return t - tail_.time * std::floor(t / tail_.time);
  return t;
}

double FormulaReference::value(double t) const { return value_(local_time(t)); }

double FormulaReference::derivative(double t) const {
  if (tail_.kind == ReferenceTail::Kind::kConstantAfter && t > tail_.time) return 0.0;
  return derivative_(local_time(t));
}

namespace {

// The first proven jump of y or y' inside (0, T), described; empty when none is found.
std::string jump_inside(const AgeFunction& y, const AgeFunction& dy, double T) {
  for (const auto& [f, name] : {std::pair{&y, "y_ref"}, std::pair{&dy, "y_ref'"}}) {
    for (const Breakpoint& b : f->jumps(0.0, T))
      if (b.lo > 0 && b.hi < T)
        return std::string(name) + " jumps at t = " + significant(b.at) +
               " (a discontinuity of the formula inside [0, " + significant(T) + "])";
  }
  return {};
}

}  // namespace

std::string FormulaReference::smoothness_defect() const {
  const double T = tail_.time;
  if (tail_.kind == ReferenceTail::Kind::kUnbounded || !(T > 0)) return {};
  // y'/y from the left at T (the derivative tree at the double below T).
  const double before = derivative_(std::nextafter(T, 0.0)) / value_(T);
  const double scale = 1.0 / T;
  if (tail_.kind == ReferenceTail::Kind::kConstantAfter) {
    if (std::abs(before) <= kDerivativeTolerance * (std::abs(before) + scale))
      return jump_inside(value_, derivative_, T);
    return "y_ref'/y_ref = " + significant(before) + " just before t = " + significant(T) +
           " jumps to 0 where the constant tail begins";
  }
  const double after = derivative_(std::nextafter(0.0, 1.0)) / value_(0.0);
  if (std::abs(before - after) <= kDerivativeTolerance * (std::abs(before) + scale))
    return jump_inside(value_, derivative_, T);
  return "y_ref'/y_ref = " + significant(before) +
         " at the end of the period t = " + significant(T) + " but " + significant(after) +
         " at its start t = 0";
}

ReferencePtr make_formula_reference(const std::string& value, const std::string& derivative,
                                    const Constants& constants, ReferenceTail tail,
                                    const std::string& field, double horizon) {
  AgeFunction y = AgeFunction::formula(value, constants, field + ".y", "t");
  check_tail(y, tail, field);
  const double window = window_of(tail, horizon);
  AgeFunction exact = *y.derivative();  // the derivative tree of y
  if (derivative.empty())
    return std::make_shared<FormulaReference>(std::move(y), std::move(exact), tail);
  AgeFunction dy = AgeFunction::formula(derivative, constants, field + ".derivative", "t");
  check_derivative(y, exact, dy, window, field + ".derivative", derivative);
  return std::make_shared<FormulaReference>(std::move(y), std::move(dy), tail);
}

}  // namespace yieldtrack
