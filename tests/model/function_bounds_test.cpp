// Enclosures of formulas and tables, and bound_minimum(): proven lower bounds
// checked against the formulas' values, closed-form minima and dense scans.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "paper_model.h"
#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/function_bounds.h>
#include <yieldtrack/model/initial_profile.h>

namespace yieldtrack {
namespace {

AgeFunction formula(const std::string& text, const Constants& constants = {}) {
  return AgeFunction::formula(text, constants, "test");
}

// Formulas that use every operator and function of the formula language
// (powers 2..4, if-then-else, functions of many arguments).
const std::vector<std::string> kFormulas = {
    "3*a + 1",
    "a^2 - 2*a",
    "-a^3 + a^4",
    "(a - 1)^2",
    "2^a - a^0.5",
    "a < 1 ? a : 2 - a",
    "(a > 0.5 && a <= 2) || a >= 2.5 ? sin(a) : cos(a)",
    "sin(3*a) + cos(a) + tan(a/2)",
    "asin(a/4) + acos(a/4) + atan(a) + atan2(a, 1 + a)",
    "sinh(a) - cosh(a) + tanh(a)",
    "asinh(a) + acosh(1 + a) + atanh(a/4)",
    "log(a) + ln(a) + log2(a) + log10(a)",
    "exp(-1.3*a) + sqrt(a)",
    "sign(a - 1) + rint(a) + abs(1 - a)",
    "sum(a, 1, -a^2) + avg(a, 2) + min(a, 1, 2 - a) + max(a, 0.5)",
    "-a + (+a) - -(a*a)",
    "k0 * a * (2 - a)",
    "a != 1 ? 1/(a - 1) : 0",
    "a == 1",
};

// Every value computed at a point of a subinterval lies inside the enclosure of
// that subinterval, but for the roundings of the double evaluation (the C
// library's functions, a few ulps each: 1e-13 relative allowed). A broken
// enclosure misses by far more.
TEST(FormulaEnclosure, ContainsTheValuesOnRandomIntervals) {
  std::mt19937_64 random(20261221);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const std::string& text : kFormulas) {
    const AgeFunction f = formula(text, {{"k0", 2.0}});
    int enclosed = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const double from = 0.1 + 2.9 * unit(random);
      const double width = std::pow(10.0, -6 * unit(random)) * (3.0 - from);
      const double to = from + width;
      const std::optional<Interval> e = f.enclose(from, to);
      ASSERT_TRUE(e) << text;
      if (!e->bounded()) continue;  // nothing claimed (a pole of 1/(a-1), tan) here
      ++enclosed;
      for (double s : {0.0, 1.0, unit(random), unit(random), unit(random)}) {
        const double x = from + s * (to - from), v = f(x);
        const double margin = 1e-13 * (1 + std::abs(v));
        EXPECT_TRUE(e->lo - margin <= v && v <= e->hi + margin)
            << text << " at a = " << x << ": " << v << " outside [" << e->lo << ", " << e->hi
            << "]";
      }
    }
    EXPECT_GT(enclosed, 100) << text;
  }
}

TEST(FormulaEnclosure, PaperKernelIsExactlyNonnegative) {
  const std::optional<Interval> e = formula("k0*a*(2-a)", {{"k0", 2.0}}).enclose(0.0, 2.0);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->lo, 0.0);  // 0 * anything is exact: the sign is proven on one cell
  EXPECT_GE(e->hi, 2.0);  // the maximum k(1) = 2
}

TEST(FormulaEnclosure, CallableHasNone) {
  EXPECT_FALSE(AgeFunction::callable([](double a) { return a; }, "a").enclose(0, 1));
}

TEST(TableEnclosure, IsTheRangeOfTheNodesAroundTheInterval) {
  const AgeFunction t = AgeFunction::table({0, 1, 2, 3}, {1, -0.5, 2, 4}, "t");
  const Interval inside = *t.enclose(0.5, 1.5);  // nodes 0..2
  EXPECT_EQ(inside.lo, -0.5);
  EXPECT_EQ(inside.hi, 2.0);
  const Interval piece = *t.enclose(2.25, 2.75);  // one linear piece: its ends
  EXPECT_EQ(piece.lo, 2.0);
  EXPECT_EQ(piece.hi, 4.0);
  const Interval between_nodes = *t.enclose(1, 2);  // a cell of bound_minimum: its two nodes
  EXPECT_EQ(between_nodes.lo, -0.5);
  EXPECT_EQ(between_nodes.hi, 2.0);
  const Interval outside = *t.enclose(5, 6);  // constant extrapolation
  EXPECT_EQ(outside.lo, 4.0);
  EXPECT_EQ(outside.hi, 4.0);
}

// The least value of a smooth profile with its minimum at an end: the paper's
// initial profile, decreasing on [0, 2] (its derivative is negative there).
TEST(BoundMinimum, PaperProfileProvenPositiveAtItsClosedFormMinimum) {
  const double c1 = 1.24810534099089, c2 = 0.0834207165420619;
  const AgeFunction x0 = formula("c1 * exp(-1.3 * a) + c2 * a * (2 - a)", {{"c1", c1}, {"c2", c2}});
  const MinimumBound m = bound_minimum(x0, 0.0, 2.0);
  const double exact = c1 * std::exp(-2.6);  // x0(2)
  EXPECT_TRUE(m.proven);
  EXPECT_TRUE(m.positive());
  EXPECT_TRUE(m.closed);
  EXPECT_LE(m.lower, exact);
  EXPECT_NEAR(m.value, exact, 1e-15);
  EXPECT_EQ(m.where, 2.0);
  EXPECT_LT(m.cells, 50);
}

// An interior minimum: 1 + sin(3a)/2 on [0, 3] is least, 0.5, at a = pi/2.
TEST(BoundMinimum, InteriorMinimumBracketedToTheTolerance) {
  const MinimumBound m = bound_minimum(formula("1 + 0.5*sin(3*a)"), 0.0, 3.0);
  EXPECT_TRUE(m.proven);
  EXPECT_TRUE(m.closed);
  EXPECT_LE(m.lower, 0.5);
  EXPECT_GE(m.value, 0.5 - 1e-15);
  EXPECT_LE(m.value - m.lower, 1e-9);
  EXPECT_NEAR(m.where, std::numbers::pi / 2, 1e-4);
  EXPECT_TRUE(m.positive());
}

TEST(BoundMinimum, NegativeValueFound) {
  const MinimumBound m = bound_minimum(formula("exp(-a) - 0.5"), 0.0, 2.0);  // < 0 after ln 2
  EXPECT_LT(m.value, 0.0);
  EXPECT_FALSE(m.nonnegative());
  EXPECT_NEAR(m.value, std::exp(-2.0) - 0.5, 1e-9);
}

// (a - 1)^2 is proven >= 0 (an even power), a^2 - 2a + 1, the same function,
// is not: naive interval arithmetic loses the cancellation near a = 1. The
// bound says so instead of claiming the sign.
TEST(BoundMinimum, SameFunctionProvenOrNotByItsFormula) {
  const MinimumBound square = bound_minimum(formula("(a - 1)^2"), 0.0, 2.0);
  EXPECT_TRUE(square.proven);
  EXPECT_TRUE(square.nonnegative());
  EXPECT_EQ(square.lower, 0.0);
  const MinimumBound expanded = bound_minimum(formula("a^2 - 2*a + 1"), 0.0, 2.0);
  EXPECT_TRUE(expanded.proven);
  EXPECT_GE(expanded.value, 0.0);        // no negative value exists ...
  EXPECT_FALSE(expanded.nonnegative());  // ... but the sign is not proven
  EXPECT_LT(expanded.lower, 0.0);
  EXPECT_GT(expanded.lower, -1e-3);
  EXPECT_GE(expanded.cells, MinimumOptions{}.max_cells);  // the budget was spent trying
}

TEST(BoundMinimum, PoleIsNotFinite) {
  const MinimumBound m = bound_minimum(formula("1/(a - 1)"), 0.0, 2.0);  // a = 1 is a midpoint
  EXPECT_FALSE(m.finite);
  EXPECT_EQ(m.where, 1.0);
  EXPECT_FALSE(m.nonnegative());
}

TEST(BoundMinimum, CallableIsSampledNotProven) {
  const AgeFunction f = AgeFunction::callable([](double a) { return 1 + a; }, "1 + a");
  const MinimumBound m = bound_minimum(f, 0.0, 2.0);
  EXPECT_FALSE(m.proven);
  EXPECT_EQ(m.value, 1.0);
  EXPECT_EQ(m.lower, m.value);
  EXPECT_EQ(m.cells, 0);
}

TEST(BoundMinimum, TableMinimumIsItsLeastNode) {
  const AgeFunction t = AgeFunction::table({0, 0.5, 1.5, 2}, {1, 0.25, 3, 2}, "t");
  const MinimumBound m = bound_minimum(t, 0.0, 2.0);
  EXPECT_TRUE(m.proven);
  EXPECT_EQ(m.lower, 0.25);
  EXPECT_EQ(m.value, 0.25);
  EXPECT_EQ(m.where, 0.5);
}

TEST(BoundMinimum, BadIntervalOrOptionsAreErrors) {
  const AgeFunction f = formula("a");
  EXPECT_THROW(bound_minimum(f, 2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(bound_minimum(f, 0.0, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
  MinimumOptions none;
  none.max_cells = 0;
  EXPECT_THROW(bound_minimum(f, 0.0, 1.0, none), std::invalid_argument);
  EXPECT_THROW(f.enclose(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(f.enclose(std::nan(""), 1.0), std::invalid_argument);
}

TEST(AssumptionA1, PaperModelProven) {
  const AssumptionCheck a1 = check_a1(build_model(testing::paper_spec()));
  EXPECT_TRUE(a1.ok);
  EXPECT_TRUE(a1.proven);
  EXPECT_NE(a1.message.find("proven by interval arithmetic"), std::string::npos) << a1.message;
}

// A kernel whose sign interval arithmetic cannot prove: A1 is not failed, but
// not proven either, and the message says which function and why.
TEST(AssumptionA1, UnprovableSignIsReportedNotClaimed) {
  ModelSpec spec = testing::paper_spec(false);
  spec.birth_kernel = testing::formula_spec("k0*(a^2 - 2*a + 1)", "birth_kernel");
  const AssumptionCheck a1 = check_a1(build_model(spec));
  EXPECT_TRUE(a1.ok);
  EXPECT_FALSE(a1.proven);
  EXPECT_EQ(a1.message.rfind("A1 not proven", 0), 0u) << a1.message;
  EXPECT_NE(a1.message.find("k(a) >= 0: interval arithmetic bounds it below by"), std::string::npos)
      << a1.message;
}

// x* on subintervals: every computed value lies in the enclosure, and the
// enclosure proves x* > 0 (the equilibrium profile as initial profile).
TEST(ProfileEnclosure, ContainsTheEquilibriumProfileAndProvesItPositive) {
  const Equilibrium e = Equilibrium::compute(build_model(testing::paper_spec()));
  for (double from = 0; from < 2; from += 0.125) {
    const double to = from + 0.125;
    const std::optional<Interval> x = e.profile_enclosure(from, to);
    ASSERT_TRUE(x);
    EXPECT_GT(x->lo, 0.0);
    for (double s : {0.0, 0.3, 0.7, 1.0}) {
      const double v = e.profile(from + s * (to - from));
      EXPECT_TRUE(x->lo <= v && v <= x->hi) << v << " outside [" << x->lo << ", " << x->hi << "]";
    }
  }
}

// make_compatible() keeps the proof: its result c x0 (1 + beta phi) has an
// enclosure built from x0's, so A3 is proven for it as for x0.
TEST(ProfileEnclosure, MadeCompatibleProfileIsProvenPositive) {
  const Equilibrium e = Equilibrium::compute(build_model(testing::paper_spec()));
  const AgeFunction x0 = make_compatible(e, formula("exp(-a)"));
  const A3Check a3 = check_a3(e, x0);
  EXPECT_TRUE(a3.ok) << a3.message;
  EXPECT_TRUE(a3.proven) << a3.message;
  const A3Check sampled =
      check_a3(e, AgeFunction::callable([x0](double a) { return x0(a); }, "x0 without enclosure"));
  EXPECT_TRUE(sampled.ok);
  EXPECT_FALSE(sampled.proven);
  EXPECT_EQ(sampled.message.rfind("A3 not proven", 0), 0u) << sampled.message;
}

}  // namespace
}  // namespace yieldtrack
