// The formula language: the parser's precedence and errors, the double values
// against MPFR in 128 bits (also where muparser's log formulas were wrong),
// arrays against points, the interval evaluation of numbers, pi and constant
// boxes, and with_constants.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "tests/expr/mpfr_reference.h"
#include <yieldtrack/expr/parser.h>

namespace yieldtrack {
namespace {

Expression parse(const std::string& text, const std::map<std::string, double>& constants = {}) {
  return parse_expression(text, "a", constants);
}

double value(const std::string& text, double a = 0.7) { return parse(text)(a); }

TEST(ExpressionParser, PrecedenceAndAssociativityAreMuparsers) {
  EXPECT_EQ(value("-2^2"), -4);    // the sign binds looser than ^
  EXPECT_EQ(value("2^-2"), 0.25);  // a sign may start an exponent
  EXPECT_EQ(value("2^3^2"), 512);  // ^ associates to the right
  EXPECT_EQ(value("2^-3^2"), std::pow(2.0, -9.0));
  EXPECT_EQ(value("1-2-3"), -4);  // - and / to the left
  EXPECT_EQ(value("8/2/2"), 2);
  EXPECT_EQ(value("3>2>1"), 0);          // (3 > 2) > 1
  EXPECT_EQ(value("1+2<3"), 0);          // comparisons below + -
  EXPECT_EQ(value("1<2&&0"), 0);         // && below comparisons
  EXPECT_EQ(value("1||0&&0"), 1);        // || below &&
  EXPECT_EQ(value("0 ? 2 : 3 + 4"), 7);  // ?: below everything
  EXPECT_EQ(value("1?2:0?3:4"), 2);      // and nested to the right
  EXPECT_EQ(value("0?2:0?3:4"), 4);
  EXPECT_EQ(value("a<0.5?1:2+3", 0.7), 5);
  EXPECT_EQ(value("a++a", 0.25), 0.5);
  EXPECT_EQ(value(".5+1."), 1.5);
  EXPECT_EQ(value("1E-2"), 0.01);
  EXPECT_EQ(value("sum(1,2,3)"), 6);
  EXPECT_EQ(value("avg(1,2)"), 1.5);
  EXPECT_EQ(value("min(3,1,2)"), 1);
  EXPECT_EQ(value("max(3,1,2)"), 3);
  EXPECT_EQ(value("rint(2.5)"), 3);
  EXPECT_EQ(value("rint(-2.5)"), -2);
  EXPECT_EQ(value("sign(-0.3)"), -1);
  EXPECT_EQ(value("ln(a) - log(a)"), 0);  // both natural
  EXPECT_EQ(value("log10(1000)"), 3);
  EXPECT_EQ(value("pi"), std::numbers::pi);
}

std::string parse_error(const std::string& text) {
  try {
    parse(text, {{"k0", 1.0}});
  } catch (const ParseError& e) {
    return e.what();
  } catch (const UndefinedNamesError& e) {
    return e.what();
  }
  return "parsed";
}

TEST(ExpressionParser, ErrorsNameTheColumnAndWhatWasExpected) {
  EXPECT_EQ(parse_error("k0*a*(2-a"), "col 10: expected ')'");
  EXPECT_EQ(parse_error("k0 * a * (2 -"), "col 14: expected a number, a name or '('");
  EXPECT_EQ(parse_error("a+"), "col 3: expected a number, a name or '('");
  EXPECT_EQ(parse_error("--a"), "col 2: expected a number, a name or '(', found '-a'");
  EXPECT_EQ(parse_error("a b"), "col 3: expected an operator or the end of the formula, found 'b'");
  EXPECT_EQ(parse_error("sin a"), "col 5: expected '(' after the function sin");
  EXPECT_EQ(parse_error("sin(1, 2)"), "col 1: sin takes 1 argument, not 2");
  EXPECT_EQ(parse_error("atan2(1)"), "col 1: atan2 takes 2 arguments, not 1");
  EXPECT_EQ(parse_error("1e"), "col 2: expected the digits of an exponent");
  EXPECT_EQ(parse_error("a ? 1"), "col 6: expected ':'");
  EXPECT_EQ(parse_error(""), "col 1: expected a formula");
  EXPECT_EQ(parse_error("k0(a)").substr(0, 28), "col 1: 'k0' is not a functio");
  EXPECT_EQ(parse_error("a**2"), "col 3: expected a number, a name or '(', found '*2'");
  // Every undefined name at once, each once, in order.
  EXPECT_EQ(parse_error("b*c + b + sin(d)"), "undefined name(s) 'b', 'c', 'd'");
}

TEST(ExpressionParser, StructureNamesVariableConstantsAndNonSmoothNodes) {
  const Expression e = parse("k0*abs(a - 1) + min(a, c) + (a < 1) + 2*mu",
                             {{"k0", 1}, {"c", 2}, {"mu", 3}, {"unused", 4}});
  EXPECT_TRUE(e.uses_variable());
  EXPECT_EQ(e.used_constants(), (std::vector<std::string>{"c", "k0", "mu"}));
  std::vector<std::string> kinds;
  for (const int i : e.nonsmooth_nodes()) kinds.push_back(operation_name(e.nodes()[i].op));
  EXPECT_EQ(kinds, (std::vector<std::string>{"abs", "min", "<"}));
  EXPECT_FALSE(parse("2*k0 + pi", {{"k0", 1}}).uses_variable());
}

struct FunctionCase {
  const char* name;
  reference::MpfrUnary exact;
  std::vector<double> points;
  double ulps;  // glibc's documented maximum error on x86-64 (sqrt: correctly rounded)
};

// Double values against MPFR, at ordinary points and where muparser's log formulas of asinh,
// acosh and atanh lost every digit or overflowed (asinh(-5e7), atanh(1e-10), acosh(1e300)).
TEST(ExpressionValues, EveryFunctionIsTheTrueFunctionToGlibcsAccuracy) {
  const std::vector<FunctionCase> cases = {
      {"sin", mpfr_sin, {0.5, -3, 1e6, 1e-300, 100}, 1},
      {"cos", mpfr_cos, {0.5, -3, 1e6, 1e-300, 100}, 1},
      {"tan", mpfr_tan, {0.5, -1.5, 1e6, 1e-300}, 1},
      {"asin", mpfr_asin, {0.5, -0.999999, 1e-300, 1}, 1},
      {"acos", mpfr_acos, {0.5, -0.999999, 1e-300, 1}, 1},
      {"atan", mpfr_atan, {0.5, -1e300, 1e-300, 30}, 1},
      {"sinh", mpfr_sinh, {0.5, -30, 1e-300, 710, -710.4}, 2},
      {"cosh", mpfr_cosh, {0.5, -30, 1e-300, 710, -710.4}, 2},
      {"tanh", mpfr_tanh, {0.5, -30, 1e-300, 1e-9}, 2},
      {"asinh", mpfr_asinh, {0.5, -5e7, 1e-10, -1e300, 1e-300, 3e8}, 2},
      {"acosh", mpfr_acosh, {1.5, 1 + 1e-15, 1e300, 5e7}, 2},
      {"atanh", mpfr_atanh, {0.5, 1e-10, -1e-300, 1 - 1e-15, -(1 - 1e-15), 0.999999}, 2},
      {"exp", mpfr_exp, {0.5, -745, 709.7, 1e-300, -30}, 1},
      {"log", mpfr_log, {0.5, 1e-300, 1e300, 1 + 1e-15}, 1},
      {"ln", mpfr_log, {0.5, 1e-300, 1e300, 1 + 1e-15}, 1},
      {"log2", mpfr_log2, {0.5, 1e-300, 1e300, 3}, 1},
      {"log10", mpfr_log10, {0.5, 1e-300, 1e300, 3}, 2},
      {"sqrt", mpfr_sqrt, {0.5, 1e-300, 1e300, 2}, 0.5},
  };
  for (const FunctionCase& c : cases) {
    const Expression e = parse(std::string(c.name) + "(a)");
    for (const double x : c.points) {
      const long double exact = reference::exact(c.exact, x);
      EXPECT_LE(reference::ulps(e(x), exact), c.ulps)
          << c.name << "(" << x << ") = " << e(x) << ", MPFR " << static_cast<double>(exact);
    }
  }
}

// muparser's asinh(x) = log(x + sqrt(x^2 + 1)): at -5e7 it cancels to nothing; the test above
// would fail on it (this is the check that it can).
TEST(ExpressionValues, MuparsersAsinhFormulaIsFarFromTheTrueValue) {
  const double x = -5e7;
  const double muparser = std::log(x + std::sqrt(x * x + 1));
  const long double exact = reference::exact(mpfr_asinh, x);
  EXPECT_GT(reference::ulps(muparser, exact), 1e6);
  EXPECT_LE(reference::ulps(value("asinh(a)", x), exact), 2);
  const double y = 1e-10;
  const double muparser_atanh = 0.5 * std::log((1 + y) / (1 - y));
  EXPECT_GT(reference::ulps(muparser_atanh, reference::exact(mpfr_atanh, y)), 1e3);
}

TEST(ExpressionValues, ArraysGiveThePointValues) {
  const Expression e =
      parse("k0*a*(2-a) + sin(pi*a)/(1 + a^2) - (a < 1 ? a : 1) + exp(-1.3*a)", {{"k0", 1.5}});
  std::vector<double> x(1000), y(1000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 2.0 * i / 999;
  e.evaluate(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) ASSERT_EQ(y[i], e(x[i])) << x[i];
  std::vector<double> short_values(3);
  EXPECT_THROW(e.evaluate(x, short_values), std::invalid_argument);
}

TEST(ExpressionIntervals, NumbersAsWrittenAndPiAreEnclosedNotRounded) {
  // 0.1 is not a double: its enclosure holds one tenth, so 10 * 0.1 - 1 holds 0 (the double
  // 0.1 times 10 rounds to 1 too, but 0.1 + 0.2 - 0.3 is 5.55e-17 in doubles).
  const Interval tenth = parse("0.1").enclose(Interval::point(0));
  EXPECT_LT(tenth.lo, tenth.hi);
  EXPECT_TRUE(static_cast<long double>(tenth.lo) <= reference::decimal("0.1") &&
              reference::decimal("0.1") <= static_cast<long double>(tenth.hi));
  EXPECT_TRUE(parse("0.1 + 0.2 - 0.3").enclose(Interval::point(0)).contains(0.0));
  // 0.3 and 0.7 lie above their nearest doubles, 0.1 below: each enclosure holds the decimal.
  for (const char* text : {"0.3", "0.7", "0.1", "1.37", "2.00038"}) {
    const Interval e = parse(text).enclose(Interval::point(0));
    const long double exact = reference::decimal(text);
    EXPECT_TRUE(static_cast<long double>(e.lo) <= exact && exact <= static_cast<long double>(e.hi))
        << text;
  }
  EXPECT_NE(parse("0.1 + 0.2 - 0.3")(0), 0.0);
  EXPECT_TRUE(parse("1.5").enclose(Interval::point(0)).is_point());  // exact decimals stay exact
  const Interval pi = parse("pi").enclose(Interval::point(0));
  EXPECT_LT(pi.lo, pi.hi);
  EXPECT_EQ(pi.lo, std::numbers::pi);  // the double below pi, and the one above
  EXPECT_EQ(pi.hi, std::nextafter(std::numbers::pi, 4.0));
  EXPECT_TRUE(parse("sin(pi)").enclose(Interval::point(0)).contains(0.0));
}

TEST(ExpressionIntervals, ConstantsMayBeIntervals) {
  const Expression e = parse("k0 * a * (2 - a)", {{"k0", 1.5}});
  const Interval at_one = e.enclose(Interval::point(1), {{"k0", {1, 2}}});
  EXPECT_EQ(at_one.lo, 1);
  EXPECT_EQ(at_one.hi, 2);
  EXPECT_EQ(e.enclose(Interval::point(1)).lo, 1.5);
  EXPECT_EQ(e.enclose(Interval::point(1), {{"other", {5, 6}}}).hi, 1.5);
  const Expression moved = e.with_constants({{"k0", 4}});
  EXPECT_EQ(moved(1), 4);
  EXPECT_EQ(e(1), 1.5);
}

TEST(ExpressionIntervals, RandomBoxesOfRandomFormulasContainTheValues) {
  // A formula's enclosure on X contains its values at points of X, computed in 128 bits by
  // evaluating the same formula at x with every function exact... approximated here by the
  // double values widened by 1e-12 relative: a broken enclosure misses by far more.
  std::mt19937_64 rng(7);
  const char* formulas[] = {"k0*a*(2-a)",
                            "exp(-1.3*a)*(1 + 0.3*cos(3*a))",
                            "sqrt(a)*log(1 + a)",
                            "a < 1 ? a^2 : 2 - a",
                            "abs(a - 1.37) + min(a, 0.7)",
                            "atan2(a, 1 - a) + tanh(a) - asinh(a)",
                            "1/(a + 0.5) - a^-2"};
  for (const char* text : formulas) {
    const Expression e = parse(text, {{"k0", 1.5}});
    for (int i = 0; i < 300; ++i) {
      const double lo = std::uniform_real_distribution<double>(0.05, 2)(rng);
      const double hi = lo + std::uniform_real_distribution<double>(0, 0.3)(rng);
      const Interval box = e.enclose({lo, hi});
      for (int k = 0; k <= 8; ++k) {
        const double x = lo + (hi - lo) * k / 8;
        const double v = e(x), margin = 1e-12 * (1 + std::abs(v));
        EXPECT_TRUE(box.lo <= v + margin && v - margin <= box.hi)
            << text << " at " << x << " = " << v << " not in [" << box.lo << ", " << box.hi << "]";
      }
    }
  }
}

}  // namespace
}  // namespace yieldtrack
