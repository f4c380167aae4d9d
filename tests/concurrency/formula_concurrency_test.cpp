// Formulas evaluated on many threads at once: a shared AgeFunction and its
// copies give exactly the values of a serial evaluation, and formulas built
// and destroyed on a thread never see another formula's parser.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/concurrency/parallel.h"
#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/function_bounds.h>

namespace yieldtrack {
namespace {

constexpr int kFormulaThreads = 8;
constexpr int kPoints = 2000;

double sample_point(int i) { return 2.0 * i / kPoints; }

// The sum of f over the sample points with the sample index as weight, so
// that a value taken at the wrong point (another thread's) changes it.
std::vector<double> samples(const AgeFunction& f, int offset) {
  std::vector<double> values;
  for (int i = 0; i < kPoints; ++i) values.push_back(f(sample_point((i + offset) % kPoints)));
  return values;
}

TEST(FormulaConcurrency, SharedInstanceGivesTheSerialValuesOnEightThreads) {
  const AgeFunction f =
      AgeFunction::formula("k0*a*(2-a)*exp(-mu*a) + sin(pi*a)", {{"k0", 2.0}, {"mu", 0.1}}, "k");
  const std::function<std::vector<double>(int)> job = [&](int i) { return samples(f, 37 * i); };
  const auto serial = testing::run_serially(4 * kFormulaThreads, job);
  const auto parallel = testing::run_in_parallel(kFormulaThreads, 4 * kFormulaThreads, job);
  for (int i = 0; i < 4 * kFormulaThreads; ++i) EXPECT_EQ(parallel[i], serial[i]) << "job " << i;
  // and the values are the formula's: a closed form
  for (int i = 0; i < kPoints; i += 97) {
    const double a = sample_point(i);
    EXPECT_NEAR(serial[0][i], 2 * a * (2 - a) * std::exp(-0.1 * a) + std::sin(std::numbers::pi * a),
                1e-14);
  }
}

// Enclosures run each thread's own parser's bytecode: the proven minimum of
// a shared formula on eight threads is the serial one, bit for bit.
TEST(FormulaConcurrency, SharedInstanceGivesTheSerialBoundsOnEightThreads) {
  const AgeFunction f = AgeFunction::formula("1 + 0.5*sin(3*a) + 0.1*a", {}, "x0");
  const std::function<std::vector<double>(int)> job = [&](int i) {
    const MinimumBound m = bound_minimum(f, 0.0, 1.0 + 0.25 * (i % 8));
    return std::vector<double>{m.lower, m.value, m.where, double(m.cells)};
  };
  const auto serial = testing::run_serially(4 * kFormulaThreads, job);
  const auto parallel = testing::run_in_parallel(kFormulaThreads, 4 * kFormulaThreads, job);
  for (int i = 0; i < 4 * kFormulaThreads; ++i) EXPECT_EQ(parallel[i], serial[i]) << "job " << i;
  EXPECT_NE(serial[0], serial[7]);  // the intervals differ, so equality is not vacuous
  EXPECT_GT(serial[0][0], 0.0);     // positive, proven
}

TEST(FormulaConcurrency, CopiesEvaluatedOnOtherThreadsAreIndependent) {
  const AgeFunction original = AgeFunction::formula("1/(1 + t*t)", {}, "w", "t");
  const std::function<std::vector<double>(int)> job = [&](int i) {
    const AgeFunction copy = original;  // a copy per job, evaluated while others run
    return samples(copy, 11 * i);
  };
  const auto parallel = testing::run_in_parallel(kFormulaThreads, 2 * kFormulaThreads, job);
  for (int i = 0; i < 2 * kFormulaThreads; ++i)
    for (int j = 0; j < kPoints; j += 53) {
      const double t = sample_point((j + 11 * i) % kPoints);
      EXPECT_EQ(parallel[i][j], 1 / (1 + t * t)) << "job " << i << " point " << j;
    }
}

// Each job builds, evaluates and drops many formulas: a parser left behind
// by a destroyed formula must never serve a new one (memory is reused).
TEST(FormulaConcurrency, NewFormulasNeverUseAParserOfADestroyedOne) {
  const std::function<int(int)> job = [](int j) {
    int wrong = 0;
    for (int n = 1; n <= 300; ++n) {
      const double c = j * 1000 + n;
      const AgeFunction f = AgeFunction::formula("c*a + 1", {{"c", c}}, "k");
      for (double a : {0.5, 1.5})
        if (f(a) != c * a + 1) ++wrong;
    }
    return wrong;
  };
  for (int wrong : testing::run_in_parallel(kFormulaThreads, kFormulaThreads, job))
    EXPECT_EQ(wrong, 0);
}

TEST(FormulaConcurrency, ConstantFormulasKeepTheirTextAndValue) {
  const Constants constants{{"mu", 0.25}};
  const AgeFunction number = AgeFunction::formula(" 0.125 ", constants, "mortality");
  const AgeFunction name = AgeFunction::formula("mu", constants, "mortality");
  const AgeFunction expression = AgeFunction::formula("2*mu + pi", constants, "mortality");
  EXPECT_EQ(number(3.0), 0.125);
  EXPECT_EQ(name(3.0), 0.25);
  EXPECT_EQ(expression(3.0), 0.5 + std::numbers::pi);
  EXPECT_EQ(number.description(), " 0.125 ");
  EXPECT_EQ(name.description(), "mu");
  EXPECT_EQ(expression.description(), "2*mu + pi");
  EXPECT_FALSE(name.is_table());
}

}  // namespace
}  // namespace yieldtrack
