// One biology on age axes of every length: mu = 0.1 + 0.01 a^3 (survival
// exp(-0.1 a - 0.0025 a^4) is below 1e-300 from a = 23.3 on), k = k0 a^2 e^{-a},
// p = 1, k0 calibrated to D* = 1, written with A = 30, 50, 300, 3000 and
// 10000. The ages past the effective support carry nothing, so every A gives
// the same model: the calibrated k0 against an independent adaptive quadrature
// of the closed-form survival on [0, 40], the spectrum's first roots against
// F(s) = 0 by the same independent quadrature, and the roots, sigma_max and
// the B3 integral the same for every A to 1e-8.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <complex>

#include "tests/model/paper_model.h"
#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/effective_support.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/spectrum.h>

namespace yieldtrack {
namespace {

ModelSpec ageing_spec(double age_max) {
  ModelSpec spec = testing::paper_spec(true);
  spec.age_max = age_max;
  spec.mortality = testing::formula_spec("0.1 + 0.01*a^3", "mortality");
  spec.birth_kernel = testing::formula_spec("k0*a^2*exp(-a)", "birth_kernel");
  return spec;
}

// exp(-D a - int_0^a mu) in closed form.
double survival(double d, double a) { return std::exp(-d * a - 0.1 * a - 0.0025 * std::pow(a, 4)); }

template <class F>
auto integral(F f) {
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, 0.0, 40.0, 20, 1e-15);
}

// k0 with int k0 a^2 e^{-a} S = 1 at D = 1.
double independent_k0() {
  return 1.0 / integral([](double a) { return a * a * std::exp(-a) * survival(1.0, a); });
}

// F(s) + 1 = int k~ e^{-s a} with k~ from the closed form.
std::complex<double> independent_characteristic(double k0, std::complex<double> s) {
  const auto re = integral([&](double a) {
    return (k0 * a * a * std::exp(-a) * survival(1.0, a) * std::exp(-s * a)).real();
  });
  const auto im = integral([&](double a) {
    return (k0 * a * a * std::exp(-a) * survival(1.0, a) * std::exp(-s * a)).imag();
  });
  return {re, im};
}

struct Figures {
  double k0, dilution, sigma_max, b3, support;
  std::vector<std::complex<double>> roots;
};

Figures figures(double age_max) {
  const AgeModel model = build_model(ageing_spec(age_max));
  const Equilibrium e = Equilibrium::compute(model);
  const Spectrum s = compute_spectrum(e);
  EXPECT_TRUE(s.complete) << "A = " << age_max;
  const B3Check b3 = check_b3(e);
  return {model.constants.at("k0"), e.dilution(), b3.sigma_max, b3.value, model.age_max, s.roots};
}

TEST(EffectiveSupport, ASurvivalThatNeverUnderflowsKeepsTheWrittenAxis) {
  // int_0^20 mu = 2 + 400: exp(-402) is small but representable.
  const AgeModel model = build_model(ageing_spec(20.0));
  EXPECT_FALSE(model.support.truncated);
  EXPECT_EQ(model.age_max, 20.0);
  EXPECT_EQ(model.written_age_max(), 20.0);
}

TEST(EffectiveSupport, EndsWhereTheSurvivalTimesTheKernelFallsBelow1e300) {
  const AgeModel model = build_model(ageing_spec(3000.0));
  ASSERT_TRUE(model.support.truncated);
  EXPECT_TRUE(model.support.proven);
  EXPECT_EQ(model.written_age_max(), 3000.0);
  const double c = model.age_max;
  // Beyond c: S0 sup f <= 1e-300 max S0 f (the closed form; f = max(k, 1), so sup f = 1 there).
  double reference = 0;
  for (double a = 0; a <= c; a += 1e-3)
    reference = std::max(reference, survival(0.0, a) * std::max(1.0, model.birth_kernel(a)));
  EXPECT_LE(survival(0.0, c), 1e-300 * reference);
  // ... and c is not far past that point: the survival there is above 1e-330 of it.
  EXPECT_GT(std::log(survival(0.0, c) / reference), std::log(1e-300) - 30.0);
}

TEST(EffectiveSupport, RefusesNothingWhenTheDilutionMayBeNegative) {
  ModelSpec spec = ageing_spec(300.0);
  spec.dilution_min = -0.5;
  const AgeModel model = build_model(spec);
  EXPECT_FALSE(model.support.truncated);
  EXPECT_EQ(model.age_max, 300.0);
}

class LongAgeAxis : public ::testing::TestWithParam<double> {};

TEST_P(LongAgeAxis, GivesTheSameModelAsTheShortestAxis) {
  static const Figures shortest = figures(30.0);
  const double k0 = independent_k0();
  const Figures f = figures(GetParam());
  EXPECT_NEAR(f.k0, k0, 1e-8 * k0);
  EXPECT_NEAR(f.dilution, 1.0, 1e-10);
  EXPECT_NEAR(f.support, shortest.support, 1e-9 * shortest.support);
  EXPECT_NEAR(f.sigma_max, shortest.sigma_max, 1e-8 * shortest.sigma_max);
  EXPECT_NEAR(f.b3, shortest.b3, 1e-8);
  ASSERT_GE(f.roots.size(), 5u);
  ASSERT_EQ(f.roots.size(), shortest.roots.size());
  for (std::size_t i = 1; i < 5; ++i) {
    EXPECT_LT(std::abs(f.roots[i] - shortest.roots[i]), 1e-8 * std::abs(shortest.roots[i]))
        << "root " << i;
    EXPECT_LT(std::abs(independent_characteristic(k0, f.roots[i]) - 1.0), 1e-9) << "root " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Ages, LongAgeAxis, ::testing::Values(30.0, 50.0, 300.0, 3000.0, 10000.0));

}  // namespace
}  // namespace yieldtrack
