// LogDerivativeEnclosure: the enclosures of q = y'/y hold q's values on
// random cells (the double values, within their rounding), the mean value
// form shrinks like the square of the width and the naive one like the width,
// and switches hold the kinks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/log_derivative_enclosure.h>

namespace yieldtrack {
namespace {

AgeFunction time_formula(const std::string& text) {
  return AgeFunction::formula(text, {}, "reference.y", "t");
}

LogDerivativeEnclosure enclosure_of(const std::string& y) {
  const AgeFunction f = time_formula(y);
  return *LogDerivativeEnclosure::of(f, *f.derivative());
}

bool meets(const LogDerivativeSwitches& s, double a, double b) {
  for (const auto& [lo, hi] : s.intervals)
    if (lo <= b && a <= hi) return true;
  return false;
}

TEST(LogDerivativeEnclosure, HoldsTheValuesOnRandomCells) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> where(0.0, 3.0), width(0.0, 0.5);
  for (const std::string y :
       {"2 + sin(t)", "exp(0.3*t) + t^2", "3 + abs(t - 1.2)", "2 + (t < 1 ? t : 2 - t)",
        "1 + 0.5*exp(-((t-1.5)/0.01)^2)", "4 + min(t, 2)*cos(3*t)"}) {
    const AgeFunction f = time_formula(y), df = *f.derivative();
    const LogDerivativeEnclosure q = *LogDerivativeEnclosure::of(f, df);
    const LogDerivativeSwitches s = q.switches(0.0, 3.5);
    EXPECT_TRUE(s.complete) << y;
    for (int cell = 0; cell < 200; ++cell) {
      const double a = where(random), b = a + width(random);
      const bool smooth = s.complete && !meets(s, a, b);
      const std::optional<Interval> e = q.on(a, b, smooth);
      ASSERT_TRUE(e) << y << " on [" << a << ", " << b << "]";
      for (int i = 0; i <= 50; ++i) {
        const double t = a + (b - a) * i / 50, v = df(t) / f(t);
        const double slack = 1e-13 * (1 + std::abs(v));  // the double values' rounding
        EXPECT_GE(v, e->lo - slack) << y << " at t = " << t << ", smooth " << smooth;
        EXPECT_LE(v, e->hi + slack) << y << " at t = " << t << ", smooth " << smooth;
      }
    }
  }
}

// The excess of an enclosure over the range of q on [1 - h, 1 + h] (the range from
// 10001 points): of order h for the naive form, h^2 for the mean value form.
// y = exp(0.5 sin t): G / Y = (y 0.5 cos t) / y loses the dependency on y.
TEST(LogDerivativeEnclosure, TheMeanValueFormIsOfSecondOrder) {
  const AgeFunction f = time_formula("exp(0.5*sin(t))"), df = *f.derivative();
  const LogDerivativeEnclosure q = *LogDerivativeEnclosure::of(f, df);
  auto excess = [&](double h, bool smooth) {
    const Interval e = *q.on(1.0 - h, 1.0 + h, smooth);
    double lo = df(1.0 - h) / f(1.0 - h), hi = lo;
    for (int i = 0; i <= 10000; ++i) {
      const double t = 1.0 - h + 2 * h * i / 10000, v = df(t) / f(t);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    return (e.hi - e.lo) - (hi - lo);
  };
  const double naive_ratio = excess(1e-2, false) / excess(1e-3, false);
  const double mean_value_ratio = excess(1e-2, true) / excess(1e-3, true);
  EXPECT_GT(naive_ratio, 5);  // about 10
  EXPECT_LT(naive_ratio, 20);
  EXPECT_GT(mean_value_ratio, 50);  // about 100
  EXPECT_LT(excess(1e-3, true), excess(1e-3, false) / 20);
}

TEST(LogDerivativeEnclosure, SwitchesHoldTheKinksAndJumps) {
  const LogDerivativeSwitches s =
      enclosure_of("3 + abs(t - 1.2) + (t < 2 ? 0 : t - 2)").switches(0, 3);
  EXPECT_TRUE(s.complete);
  ASSERT_EQ(s.intervals.size(), 2u);
  EXPECT_LE(s.intervals[0].first, 1.2);
  EXPECT_GE(s.intervals[0].second, 1.2);
  EXPECT_LE(s.intervals[1].first, 2.0);
  EXPECT_GE(s.intervals[1].second, 2.0);
  EXPECT_LT(s.intervals[1].second - s.intervals[1].first, 1e-9);
}

TEST(LogDerivativeEnclosure, NothingIsProvenWithoutEnclosuresOrPositivity) {
  const AgeFunction callable = AgeFunction::callable([](double t) { return 2 + t; }, "y");
  EXPECT_FALSE(LogDerivativeEnclosure::of(callable, AgeFunction::constant(1.0)));
  const LogDerivativeEnclosure q = enclosure_of("t - 1");  // y = 0 at t = 1
  EXPECT_FALSE(q.on(0.5, 1.5, true));
  EXPECT_FALSE(q.at(1.0));
  EXPECT_TRUE(q.on(1.5, 2.5, true));
}

}  // namespace
}  // namespace yieldtrack
