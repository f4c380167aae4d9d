// Derivative trees against closed forms and central differences, in the
// variable and in constants, at non-smooth nodes (one-sided), and as trees
// with all evaluations (an interval of the derivative holds its values).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <yieldtrack/expr/parser.h>

namespace yieldtrack {
namespace {

// Central differences of steps h and h/2, Richardson-extrapolated (error O(h^6)).
double central(const Expression& f, double x, double h) {
  const auto d = [&](double s) {
    return (f(x - 2 * s) - 8 * f(x - s) + 8 * f(x + s) - f(x + 2 * s)) / (12 * s);
  };
  return (16 * d(h / 2) - d(h)) / 15;
}

struct Case {
  const char* formula;
  std::function<double(double)> derivative;  // closed form
};

TEST(ExpressionDerivative, EveryRuleAgreesWithClosedFormsAndCentralDifferences) {
  using std::cos, std::sin, std::exp, std::sqrt, std::log, std::cosh, std::sinh, std::tanh,
      std::tan, std::pow, std::atan2;
  const std::vector<Case> cases = {
      {"k0*a*(2-a)", [](double a) { return 1.5 * (2 - 2 * a); }},
      {"exp(-1.3*a)", [](double a) { return -1.3 * exp(-1.3 * a); }},
      {"sin(3*a)", [](double a) { return 3 * cos(3 * a); }},
      {"cos(a^2)", [](double a) { return -2 * a * sin(a * a); }},
      {"tan(a)", [](double a) { return 1 / (cos(a) * cos(a)); }},
      {"asin(a/2)", [](double a) { return 0.5 / sqrt(1 - a * a / 4); }},
      {"acos(a/2)", [](double a) { return -0.5 / sqrt(1 - a * a / 4); }},
      {"atan(a)", [](double a) { return 1 / (1 + a * a); }},
      {"sinh(a)", [](double a) { return cosh(a); }},
      {"cosh(a)", [](double a) { return sinh(a); }},
      {"tanh(a)", [](double a) { return 1 - tanh(a) * tanh(a); }},
      {"asinh(a)", [](double a) { return 1 / sqrt(a * a + 1); }},
      {"acosh(a + 1)", [](double a) { return 1 / sqrt((a + 1) * (a + 1) - 1); }},
      {"atanh(a/2)", [](double a) { return 0.5 / (1 - a * a / 4); }},
      {"log(a)", [](double a) { return 1 / a; }},
      {"ln(a)", [](double a) { return 1 / a; }},
      {"log2(a)", [](double a) { return 1 / (a * log(2.0)); }},
      {"log10(a)", [](double a) { return 1 / (a * log(10.0)); }},
      {"sqrt(a)", [](double a) { return 0.5 / sqrt(a); }},
      {"a^3", [](double a) { return 3 * a * a; }},
      {"a^a", [](double a) { return pow(a, a) * (log(a) + 1); }},
      {"2^a", [](double a) { return pow(2.0, a) * log(2.0); }},
      {"1/(1 + a*a)", [](double a) { return -2 * a / ((1 + a * a) * (1 + a * a)); }},
      {"-a/(a + 2)", [](double a) { return -2 / ((a + 2) * (a + 2)); }},
      {"atan2(a, 2 - a)", [](double a) { return 2 / ((2 - a) * (2 - a) + a * a); }},
      {"sum(a, a^2, 3)/avg(2, 4)", [](double a) { return (1 + 2 * a) / 3; }},
  };
  for (const Case& c : cases) {
    const Expression f = parse_expression(c.formula, "a", {{"k0", 1.5}});
    const Expression d = f.derivative("a");
    for (const double a : {0.3, 0.7, 1.1, 1.6}) {
      const double exact = c.derivative(a);
      EXPECT_NEAR(d(a), exact, 1e-13 * (1 + std::abs(exact))) << c.formula << " at " << a;
      EXPECT_NEAR(central(f, a, 1e-3), exact, 1e-8 * (1 + std::abs(exact)))
          << c.formula << " at " << a << " (the difference quotient)";
      // The enclosure at the point holds the exact derivative; the closed form is that but for
      // a few roundings.
      const Interval box = d.enclose(Interval::point(a));
      const double margin = 1e-13 * (1 + std::abs(exact));
      EXPECT_TRUE(box.lo - margin <= exact && exact <= box.hi + margin) << c.formula << " at " << a;
      EXPECT_LT(box.hi - box.lo, margin) << c.formula << " at " << a;
    }
  }
}

TEST(ExpressionDerivative, InAConstant) {
  const Expression f = parse_expression("k0*a*(2-a)*exp(-mu*a)", "a", {{"k0", 1.5}, {"mu", 0.1}});
  const double a = 0.8;
  EXPECT_NEAR(f.derivative("k0")(a), a * (2 - a) * std::exp(-0.1 * a), 1e-15);
  EXPECT_NEAR(f.derivative("mu")(a), -a * 1.5 * a * (2 - a) * std::exp(-0.1 * a), 1e-15);
  EXPECT_EQ(f.derivative("nothing")(a), 0);
}

TEST(ExpressionDerivative, NonSmoothNodesHaveTheirOneSidedDerivatives) {
  const auto d = [](const char* text, double a) {
    return parse_expression(text, "a", {}).derivative("a")(a);
  };
  EXPECT_EQ(d("abs(a - 1)", 0.5), -1);
  EXPECT_EQ(d("abs(a - 1)", 1.5), 1);
  EXPECT_EQ(d("min(a, 1)", 0.5), 1);
  EXPECT_EQ(d("min(a, 1)", 1.5), 0);
  EXPECT_EQ(d("max(a, 1)", 0.5), 0);
  EXPECT_EQ(d("max(2*a, 1)", 1.5), 2);
  EXPECT_EQ(d("a < 1 ? a^2 : 3*a", 0.5), 1);
  EXPECT_EQ(d("a < 1 ? a^2 : 3*a", 1.5), 3);
  EXPECT_EQ(d("sign(a - 1) + rint(a) + (a > 1) + (a && 1)", 0.7), 0);
  EXPECT_EQ(d("5*a*(a < 1.43)", 1), 5);
  EXPECT_EQ(d("5*a*(a < 1.43)", 1.5), 0);
}

TEST(ExpressionDerivative, TheDerivativeIsAFormulaWithEnclosures) {
  // (a - 1)^2 has the derivative 2 (a - 1); its interval on [0, 2] holds [-2, 2].
  const Expression d = parse_expression("(a - 1)^2", "a", {}).derivative("a");
  const Interval e = d.enclose({0, 2});
  EXPECT_LE(e.lo, -2);
  EXPECT_GE(e.hi, 2);
  EXPECT_LT(e.hi, 2.5);
  const Expression second = d.derivative("a");
  EXPECT_EQ(second(0.3), 2);
}

}  // namespace
}  // namespace yieldtrack
