// Formulas (the formula language), tables and their errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {
namespace {

TEST(AgeFunction, FormulaWithConstantsAndPi) {
  const AgeFunction f = AgeFunction::formula("k0*a*(2-a) + sin(pi*a)", {{"k0", 3.0}}, "k");
  for (double a : {0.0, 0.3, 1.7})
    EXPECT_NEAR(f(a), 3.0 * a * (2 - a) + std::sin(std::numbers::pi * a), 1e-15);
  EXPECT_EQ(f.description(), "k0*a*(2-a) + sin(pi*a)");
  EXPECT_FALSE(f.is_table());
  const AgeFunction g = AgeFunction::formula("2*t", {}, "w", "t");
  EXPECT_DOUBLE_EQ(g(1.5), 3.0);
}

TEST(AgeFunction, SyntaxErrorNamesFieldFormulaColumnAndWhatWasExpected) {
  try {
    AgeFunction::formula("k0*a*(2-a", {{"k0", 1.0}}, "model.birth_kernel");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "model.birth_kernel");
    EXPECT_EQ(e.value(), "\"k0*a*(2-a\"");
    EXPECT_EQ(e.rule(), "col 10: expected ')'");
  }
  try {
    AgeFunction::formula("a**2", {}, "mortality");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "mortality = \"a**2\": col 3: expected a number, a name or '(', found '*2'");
  }
}

TEST(AgeFunction, FormulasHaveTheirTreesDerivativesBreakpointsAndJumps) {
  const AgeFunction f = AgeFunction::formula("k0*a*abs(a - 1.37)", {{"k0", 2.0}}, "k");
  ASSERT_NE(f.tree(), nullptr);
  EXPECT_NEAR((*f.derivative())(1.0), 2 * (1.37 - 2 * 1.0),
              1e-15);  // k0 (1.37 - 2a) left of the kink
  const std::vector<double> b = f.breakpoints(0, 2);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0], 1.37, 1e-12);
  EXPECT_TRUE(f.breakpoints().empty());  // no domain, no formula breakpoints
  EXPECT_TRUE(f.jumps(0, 2).empty());
  const AgeFunction step = AgeFunction::formula("a < 1.43", {}, "k");
  ASSERT_EQ(step.jumps(0, 2).size(), 1u);
  EXPECT_NEAR(step.jumps(0, 2)[0].at, 1.43, 1e-12);
  EXPECT_TRUE(step.jumps(0, 1).empty());
  const AgeFunction table = AgeFunction::table({0, 1, 2}, {1, 2, 1}, "k");
  EXPECT_FALSE(table.derivative());
  EXPECT_EQ(table.breakpoints(0.5, 2), (std::vector<double>{1}));
}

TEST(AgeFunction, UndefinedNamesAreListed) {
  try {
    AgeFunction::formula("k1*a + b*exp(-a)", {{"k0", 1.0}}, "birth_kernel");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string rule = e.rule();
    EXPECT_NE(rule.find("'k1'"), std::string::npos) << rule;
    EXPECT_NE(rule.find("'b'"), std::string::npos) << rule;
    EXPECT_NE(rule.find("k0"), std::string::npos) << rule;  // the known names
  }
}

TEST(AgeFunction, EmptyFormulaIsAnError) {
  EXPECT_THROW(AgeFunction::formula("  ", {}, "mortality"), InputError);
}

TEST(AgeFunction, TableIsPiecewiseLinearAndConstantOutside) {
  const AgeFunction t = AgeFunction::table({0.0, 1.0, 3.0}, {1.0, 3.0, 2.0}, "k");
  EXPECT_DOUBLE_EQ(t(-1.0), 1.0);
  EXPECT_DOUBLE_EQ(t(0.5), 2.0);
  EXPECT_DOUBLE_EQ(t(2.0), 2.5);
  EXPECT_DOUBLE_EQ(t(5.0), 2.0);
  EXPECT_TRUE(t.is_table());
  EXPECT_EQ(t.breakpoints().size(), 3u);
}

TEST(AgeFunction, BadTablesAreRejectedWithTheField) {
  try {
    AgeFunction::table({0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}, "model.mortality");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "model.mortality.a[2]");
  }
  EXPECT_THROW(AgeFunction::table({0.0}, {1.0}, "k"), InputError);
  EXPECT_THROW(AgeFunction::table({0.0, 1.0}, {1.0}, "k"), InputError);
  EXPECT_THROW(AgeFunction::table({0.0, NAN}, {1.0, 2.0}, "k"), InputError);
}

TEST(AgeFunction, CallableAndConstant) {
  const AgeFunction c = AgeFunction::constant(2.5);
  EXPECT_DOUBLE_EQ(c(7.0), 2.5);
  const AgeFunction zero;
  EXPECT_DOUBLE_EQ(zero(1.0), 0.0);
  const AgeFunction f = AgeFunction::callable([](double a) { return a * a; }, "a^2", {0.5, 0.2});
  EXPECT_DOUBLE_EQ(f(3.0), 9.0);
  EXPECT_EQ(f.breakpoints().front(), 0.2);
}

// evaluate() gives what operator() gives, for every kind of function.
TEST(AgeFunction, EvaluateManyEqualsOneByOne) {
  const std::vector<AgeFunction> functions = {
      AgeFunction::formula("k0*a*(2-a) + exp(-a)", {{"k0", 3.0}}, "k"),
      AgeFunction::formula("2*k0", {{"k0", 3.0}}, "k"),
      AgeFunction::table({0.0, 1.0, 3.0}, {1.0, 3.0, 2.0}, "k"),
      AgeFunction::callable([](double a) { return a * a; }, "a^2")};
  const std::vector<double> ages = {-1.0, 0.0, 0.25, 1.0, 1.7, 3.0, 4.5};
  for (const AgeFunction& f : functions) {
    const std::vector<double> values = f.evaluate(ages);
    ASSERT_EQ(values.size(), ages.size());
    for (std::size_t i = 0; i < ages.size(); ++i)
      EXPECT_EQ(values[i], f(ages[i])) << f.description() << " at " << ages[i];
  }
  std::vector<double> too_few(2);
  EXPECT_THROW(functions[0].evaluate(ages, too_few), std::invalid_argument);
}

}  // namespace
}  // namespace yieldtrack
