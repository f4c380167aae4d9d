// A1, A2, B1, B3 on the paper's system and on broken variants.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <limits>

#include "paper_model.h"
#include <yieldtrack/model/assumptions.h>

namespace yieldtrack {
namespace {

// The B3 integral by adaptive Gauss-Kronrod on the pointwise functions
// (a second quadrature, independent of the kink splitting).
template <class Kernel, class Tail>
double b3_by_kronrod(Kernel kernel, Tail tail, double age_max, double lambda, double sigma) {
  using boost::math::quadrature::gauss_kronrod;
  const double mean = gauss_kronrod<double, 31>::integrate([&](double a) { return a * kernel(a); },
                                                           0.0, age_max, 10, 1e-15);
  auto f = [&](double a) {
    return std::exp(sigma * a) * std::abs(kernel(a) - lambda * tail(a) / mean);
  };
  return gauss_kronrod<double, 31>::integrate(f, 0.0, age_max, 20, 1e-13);
}

double b3_by_kronrod(const Equilibrium& e, double lambda, double sigma) {
  return b3_by_kronrod([&](double a) { return e.normalised_kernel(a); },
                       [&](double a) { return e.kernel_tail(a); }, e.model().age_max, lambda,
                       sigma);
}

// The paper's system in closed form (D* = 1, mu = 0.1, r = 1.1):
//   k~(a) = k0 a (2 - a) e^{-r a},  int_a^2 k~ = k0 (G(2) - G(a)) with
//   G(s) = -e^{-r s} [(2 s - s^2)/r + (2 - 2 s)/r^2 - 2/r^3].
double paper_b3_by_kronrod(double k0, double lambda, double sigma) {
  const double r = 1.1;
  auto g = [&](double s) {
    return -std::exp(-r * s) * ((2 * s - s * s) / r + (2 - 2 * s) / (r * r) - 2 / (r * r * r));
  };
  return b3_by_kronrod([&](double a) { return k0 * a * (2 - a) * std::exp(-r * a); },
                       [&](double a) { return k0 * (g(2.0) - g(a)); }, 2.0, lambda, sigma);
}

TEST(Assumptions, PaperSystemHoldsB3WithSigmaMax) {
  const Equilibrium e = Equilibrium::compute(build_model(testing::paper_spec()));
  const B3Check b3 = check_b3(e);
  EXPECT_TRUE(b3.ok) << b3.message;
  EXPECT_LT(b3.value, 1.0);
  EXPECT_GT(b3.lambda, 0.0);
  const double k0 = e.model().constants.at("k0");
  EXPECT_NEAR(b3.value, paper_b3_by_kronrod(k0, b3.lambda, 0.0), 1e-10);
  // lambda minimises: nearby lambdas are not better.
  EXPECT_GE(b3_integral(e, b3.lambda * 1.01), b3.value);
  EXPECT_GE(b3_integral(e, b3.lambda * 0.99), b3.value);
  EXPECT_NEAR(b3.sigma_max, 0.7727, 1e-4);
  EXPECT_NEAR(paper_b3_by_kronrod(k0, b3.lambda_at_sigma_max, b3.sigma_max), 1.0, 1e-8);
  // Just below sigma_max the weighted form holds, just above it fails for all lambda.
  EXPECT_LT(b3_integral(e, b3.lambda_at_sigma_max, b3.sigma_max - 1e-3), 1.0);
  for (double lambda : {0.5, 0.9, 1.0, b3.lambda_at_sigma_max, 1.2, 2.0})
    EXPECT_GT(b3_integral(e, lambda, b3.sigma_max + 1e-3), 1.0) << lambda;
  EXPECT_NE(b3.message.find("B3 holds"), std::string::npos);
  EXPECT_NE(b3.message.find("0.7726"), std::string::npos) << b3.message;
}

// The minimum over lambda against a scan (an independent minimisation of the
// integral, itself checked against Kronrod above and below): no lambda of a
// fine grid on [0, 2] does better than the one found, and the value reported
// is the Kronrod integral there.
TEST(Assumptions, MinimiseB3BeatsEveryLambdaOfAFineScan) {
  const Equilibrium e = Equilibrium::compute(build_model(testing::paper_spec()));
  const double k0 = e.model().constants.at("k0");
  for (double sigma : {0.0, 0.5, 0.77}) {
    const B3Minimum m = minimise_b3(e, sigma);
    EXPECT_NEAR(m.value, paper_b3_by_kronrod(k0, m.lambda, sigma), 1e-10) << sigma;
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 400; ++i) best = std::min(best, b3_integral(e, 0.005 * i, sigma));
    EXPECT_LE(m.value, best + 1e-10) << sigma;
    EXPECT_GT(m.lambda, 0.0);
    EXPECT_LT(m.lambda, 2.0);
  }
}

TEST(Assumptions, B3IntegralMatchesKronrodAcrossLambdaAndSigma) {
  const Equilibrium e = Equilibrium::compute(build_model(testing::paper_spec()));
  for (double sigma : {-1.0, 0.5})
    for (double lambda : {0.2, 0.87, 3.0})
      EXPECT_NEAR(b3_integral(e, lambda, sigma),
                  paper_b3_by_kronrod(e.model().constants.at("k0"), lambda, sigma), 1e-10)
          << sigma << " " << lambda;
}

TEST(Assumptions, PaperSystemPassesA1A2B1) {
  const AgeModel model = build_model(testing::paper_spec());
  EXPECT_TRUE(check_a1(model).ok);
  EXPECT_TRUE(check_a2(model).ok);
  const AssumptionCheck b1 = check_b1(model, 1.0);
  EXPECT_TRUE(b1.ok);
  EXPECT_NE(b1.message.find("D* = 1"), std::string::npos) << b1.message;
}

TEST(Assumptions, NegativeKernelFailsA1WithWhereAndValue) {
  ModelSpec spec = testing::paper_spec(false);
  spec.birth_kernel = testing::formula_spec("2*a*(2-a) - 0.5", "birth_kernel");
  const AssumptionCheck a1 = check_a1(build_model(spec));
  EXPECT_FALSE(a1.ok);
  EXPECT_NE(a1.message.find("k(a) = -0.5 < 0 at a = 0"), std::string::npos) << a1.message;
  spec = testing::paper_spec(false);
  spec.mortality = testing::formula_spec("a - 1", "mortality");
  EXPECT_FALSE(check_a1(build_model(spec)).ok);
}

TEST(Assumptions, BoundsFailA2AndB1) {
  ModelSpec spec = testing::paper_spec();
  spec.dilution_min = 1.5;
  spec.dilution_max = 0.5;
  EXPECT_FALSE(check_a2(build_model(spec)).ok);
  spec.dilution_min = 1.2;
  spec.dilution_max = 2.0;
  const AgeModel model = build_model(spec);
  const AssumptionCheck b1 = check_b1(model, Equilibrium::compute(model).dilution());
  EXPECT_FALSE(b1.ok);
  EXPECT_NE(b1.message.find("(1.2, 2)"), std::string::npos) << b1.message;
}

// A kernel concentrated near one age makes k~ far from lambda tail/mean: B3 fails,
// and sigma_max is then negative.
TEST(Assumptions, ConcentratedKernelFailsB3) {
  ModelSpec spec = testing::paper_spec(false);
  spec.birth_kernel = testing::formula_spec("50*exp(-200*(a-1.5)^2)", "birth_kernel");
  spec.dilution_min = -5;
  spec.dilution_max = 5;
  const Equilibrium e = Equilibrium::compute(build_model(spec));
  const B3Check b3 = check_b3(e);
  EXPECT_FALSE(b3.ok) << b3.message;
  EXPECT_GE(b3.value, 1.0 - 1e-12);  // int k~ = 1 at lambda = 0: exactly 1
  EXPECT_LT(b3.sigma_max, 0.0);
  EXPECT_NEAR(b3.value, b3_by_kronrod(e, b3.lambda, 0.0), 1e-9);
}

}  // namespace
}  // namespace yieldtrack
