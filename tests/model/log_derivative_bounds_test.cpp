// bound_log_derivative(): the brackets of sup and inf of y'/y hold the closed
// forms, close to the tolerance when the budget allows, and say +inf where y
// is not proven positive.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/log_derivative_bounds.h>

namespace yieldtrack {
namespace {

LogDerivativeBounds bounds_of(const std::string& y, double from, double to,
                              const LogDerivativeBoundOptions& options = {}) {
  const AgeFunction f = AgeFunction::formula(y, {}, "reference.y", "t");
  return bound_log_derivative(*LogDerivativeEnclosure::of(f, *f.derivative()), from, to, options);
}

void expect_holds(const Bracket& b, double value, const std::string& what) {
  EXPECT_LE(b.lo, value) << what;
  EXPECT_GE(b.hi, value) << what;
}

// y = 2 + 0.5 sin t: v' = 0.5 cos t / (2 + 0.5 sin t), extreme at sin t = -1/4: +-1/sqrt(15).
// y = exp(t^2 / 10) on [0, 2]: v' = t / 5, from 0 to 0.4 (extremes at the ends).
TEST(LogDerivativeBounds, BracketsHoldTheClosedFormsAndClose) {
  const LogDerivativeBounds s = bounds_of("2 + 0.5*sin(t)", 0, 2 * std::numbers::pi);
  EXPECT_TRUE(s.enclosed);
  EXPECT_TRUE(s.closed);
  expect_holds(s.sup, 1 / std::sqrt(15.0), "sup");
  expect_holds(s.inf, -1 / std::sqrt(15.0), "inf");
  EXPECT_LE(s.sup.hi - s.sup.lo, 1e-13 * s.sup.hi + 1e-15);
  EXPECT_NEAR(std::sin(s.sup.at), -0.25, 1e-6);  // where the lower end was proven
  const LogDerivativeBounds e = bounds_of("exp(t^2/10)", 0, 2);
  EXPECT_TRUE(e.closed);
  expect_holds(e.sup, 0.4, "sup");
  expect_holds(e.inf, 0.0, "inf");
  EXPECT_NEAR(e.sup.at, 2.0, 1e-12);
}

// y = 3 + |t - 1.2|: v' = -1/(4.2 - t) before 1.2 and 1/(1.8 + t) after: sup 1/3, inf -1/3
// at the kink, which is a cell of its own.
TEST(LogDerivativeBounds, AKinkIsBracketed) {
  const LogDerivativeBounds k = bounds_of("3 + abs(t - 1.2)", 0, 3);
  EXPECT_TRUE(k.enclosed);
  expect_holds(k.sup, 1.0 / 3, "sup");
  expect_holds(k.inf, -1.0 / 3, "inf");
  EXPECT_LT(k.sup.hi - 1.0 / 3, 1e-9);
  EXPECT_GT(k.inf.lo + 1.0 / 3, -1e-9);
}

TEST(LogDerivativeBounds, NothingIsProvenWhereYIsNotPositive) {
  const LogDerivativeBounds b = bounds_of("t", 0, 1);  // v' = 1/t is unbounded
  EXPECT_FALSE(b.enclosed);
  EXPECT_TRUE(std::isinf(b.sup.hi));
  EXPECT_GT(b.sup.lo, 1e3);  // proven at the points reached
  expect_holds(b.inf, 1.0, "inf");
}

TEST(LogDerivativeBounds, TheBudgetLimitsTheBoxesAndTheBracketsStayTrue) {
  LogDerivativeBoundOptions o;
  o.max_boxes = 5;
  const LogDerivativeBounds b = bounds_of("2 + 0.5*sin(t)", 0, 2 * std::numbers::pi, o);
  EXPECT_LE(b.boxes, 2 * (o.max_boxes + 1));
  EXPECT_FALSE(b.closed);
  expect_holds(b.sup, 1 / std::sqrt(15.0), "sup");
  expect_holds(b.inf, -1 / std::sqrt(15.0), "inf");
  o.max_boxes = 0;
  EXPECT_THROW(bounds_of("2 + t", 0, 1, o), std::invalid_argument);
  EXPECT_THROW(bounds_of("2 + t", 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace yieldtrack
