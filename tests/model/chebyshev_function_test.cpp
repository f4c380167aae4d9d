// chebyshev_function: a vectorised sampler rebuilt as a piecewise Chebyshev
// interpolant, checked against the functions it samples (closed forms).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/model/vectorised_sampler.h"
#include <yieldtrack/model/chebyshev_function.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {
namespace {

using testing::vectorised;

double max_error(const AgeFunction& g, double (*f)(double), double lo, double hi) {
  double error = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double x = lo + (hi - lo) * (i + 0.37 * std::sin(i)) / 1000.0;
    if (x < lo || x > hi) continue;
    error = std::max(error, std::abs(g(x) - f(x)));
  }
  return error;
}

double gaussian(double a) { return std::exp(-a * a); }
double kink(double a) { return std::abs(a - 0.3); }
double oscillation(double a) { return std::sin(40 * a); }

TEST(ChebyshevFunction, SmoothFunctionToRoundOff) {
  ChebyshevSummary s;
  AgeFunction g = chebyshev_function(vectorised(gaussian), 0, 2, "gaussian", "k", {}, &s);
  EXPECT_LT(max_error(g, gaussian, 0, 2), 1e-14);
  EXPECT_EQ(s.panels, 1);
  EXPECT_TRUE(s.converged);
  EXPECT_LE(s.calls, 3);                    // degrees 16, 32, (64)
  EXPECT_DOUBLE_EQ(g(5.0), gaussian(2.0));  // held outside [lo, hi]
}

// Within rounding of a node (the end 0 and the double just above it) the
// barycentric formula's weights would overflow: the value is still the
// function's, finite, for the interpolant and for its derivative.
TEST(ChebyshevFunction, FiniteWithinRoundingOfANode) {
  AgeFunction g = chebyshev_function(vectorised(oscillation), 0, 2, "sin(40 a)", "k");
  ChebyshevPair pair =
      chebyshev_function_and_derivative(vectorised(gaussian), 0, 2, "gaussian", "k");
  for (double x : {std::nextafter(0.0, 1.0), 1e-310, 1e-300, std::nextafter(2.0, 0.0)}) {
    EXPECT_NEAR(g(x), oscillation(x), 1e-12) << x;
    EXPECT_NEAR(pair.value(x), gaussian(x), 1e-13) << x;
    EXPECT_NEAR(pair.derivative(x), -2 * x * gaussian(x), 1e-10) << x;
  }
}

TEST(ChebyshevFunction, OscillationNeedsHigherDegree) {
  ChebyshevSummary s;
  AgeFunction g = chebyshev_function(vectorised(oscillation), 0, 2, "sin", "k", {}, &s);
  EXPECT_LT(max_error(g, oscillation, 0, 2), 1e-12);
  EXPECT_TRUE(s.converged);
}

TEST(ChebyshevFunction, KinkIsIsolatedByPanels) {
  ChebyshevSummary s;
  AgeFunction g = chebyshev_function(vectorised(kink), 0, 1, "kink", "k", {}, &s);
  EXPECT_GT(s.panels, 1);
  EXPECT_EQ(g.breakpoints().size(), static_cast<std::size_t>(s.panels - 1));
  EXPECT_LT(max_error(g, kink, 0, 1), 1e-9);
}

TEST(ChebyshevFunction, BadSamplesAreInputErrors) {
  auto nan = [](const std::vector<double>& x) { return std::vector<double>(x.size(), NAN); };
  EXPECT_THROW(chebyshev_function(nan, 0, 1, "nan", "model.mortality"), InputError);
  auto short_answer = [](const std::vector<double>&) { return std::vector<double>(2, 1.0); };
  EXPECT_THROW(chebyshev_function(short_answer, 0, 1, "short", "k"), InputError);
  EXPECT_THROW(chebyshev_function(vectorised(gaussian), 1, 1, "empty", "k"), InputError);
}

}  // namespace
}  // namespace yieldtrack
