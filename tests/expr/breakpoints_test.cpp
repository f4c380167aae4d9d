// Breakpoints: interval bisection finds the switches of abs, min, max, sign,
// rint, comparisons and ?: to 1e-12, kinks are kinks and jumps jumps, smooth
// formulas have none.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <yieldtrack/expr/parser.h>

namespace yieldtrack {
namespace {

struct Expected {
  double at;
  bool jump;
};

void expect_breakpoints(const std::string& text, double lo, double hi,
                        const std::vector<Expected>& expected) {
  const BreakpointSearch s = parse_expression(text, "a", {{"k0", 1.5}}).breakpoints(lo, hi);
  EXPECT_TRUE(s.complete) << text;
  ASSERT_EQ(s.points.size(), expected.size()) << text;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(s.points[i].at, expected[i].at, 1e-12) << text;
    EXPECT_LE(s.points[i].lo, expected[i].at) << text;
    EXPECT_GE(s.points[i].hi, expected[i].at) << text;
    EXPECT_LE(s.points[i].hi - s.points[i].lo, 4e-12) << text;
    EXPECT_EQ(s.points[i].jump, expected[i].jump) << text << " at " << expected[i].at;
  }
}

TEST(ExpressionBreakpoints, KinksAndJumpsAreLocatedTo1e12AndClassified) {
  expect_breakpoints("k0*a*(2-a)*abs(a - 1.37)", 0, 2, {{1.37, false}});
  expect_breakpoints("k0*a*(a < 1.43)", 0, 2, {{1.43, true}});
  expect_breakpoints("a < 1 ? a : 1", 0, 2, {{1, false}});  // continuous: a kink
  expect_breakpoints("a < 1 ? a : 2", 0, 2, {{1, true}});
  expect_breakpoints("min(a, 0.7) + max(a, 1.2)", 0, 2, {{0.7, false}, {1.2, false}});
  expect_breakpoints("sign(a - 0.5)", 0, 2, {{0.5, true}});
  expect_breakpoints("rint(2*a)", 0, 2, {{0.25, true}, {0.75, true}, {1.25, true}, {1.75, true}});
  expect_breakpoints("(a - 1)*sign(a - 1)", 0, 2, {{1, false}});  // |a - 1| written so
  expect_breakpoints("a > 0.3 && a < 0.6", 0, 2, {{0.3, true}, {0.6, true}});
  expect_breakpoints("abs(sin(pi*a))", 0.5, 3.5, {{1, false}, {2, false}, {3, false}});
}

TEST(ExpressionBreakpoints, SmoothFormulasAndSwitchesAtTheEndsHaveNone) {
  expect_breakpoints("k0*a*(2-a)", 0, 2, {});
  expect_breakpoints("exp(-1.3*a)*(1 + 0.3*cos(3*a))", 0, 2, {});
  expect_breakpoints("abs(a)", 0, 2, {});     // the switch at a = 0 is the end
  expect_breakpoints("min(a, 5)", 0, 2, {});  // never switches on [0, 2]
  expect_breakpoints("a < 3 ? a : 0", 0, 2, {});
}

TEST(ExpressionBreakpoints, ABudgetThatRunsOutSaysSo) {
  const BreakpointSearch s = parse_expression("rint(1000*a)", "a", {})
                                 .breakpoints(0, 2, {.tolerance = 1e-12, .budget = 50});
  EXPECT_FALSE(s.complete);
}

}  // namespace
}  // namespace yieldtrack
