// sampled_reference and chebyshev_function_and_derivative: a reference
// rebuilt from samples of y (and y'), checked against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/model/vectorised_sampler.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/sampled_reference.h>

namespace yieldtrack {
namespace {

using testing::vectorised;

double wave(double t) { return 2 + 0.5 * std::sin(t) + 0.1 * std::cos(3 * t); }
double wave_rate(double t) { return 0.5 * std::cos(t) - 0.3 * std::sin(3 * t); }
double bump(double t) { return std::exp(-t * t); }
double bump_rate(double t) { return -2 * t * std::exp(-t * t); }

constexpr double kPeriod = 2 * std::numbers::pi;

TEST(ChebyshevDerivative, DerivativeOfTheInterpolantMatchesTheClosedForm) {
  const ChebyshevPair p = chebyshev_function_and_derivative(vectorised(bump), 0, 3, "bump", "y");
  double value = 0, rate = 0;
  for (int i = 0; i <= 997; ++i) {
    const double t = 3.0 * i / 997;
    value = std::max(value, std::abs(p.value(t) - bump(t)));
    rate = std::max(rate, std::abs(p.derivative(t) - bump_rate(t)));
  }
  EXPECT_LT(value, 1e-14);
  EXPECT_LT(rate, 1e-11);
  EXPECT_GT(rate, 0);  // computed, not copied from a closed form
}

TEST(SampledReference, PeriodicTailWrapsTheSampledPeriod) {
  SampledReferenceOptions o;
  o.tail = {ReferenceTail::Kind::kPeriodic, kPeriod};
  o.field = "reference";
  for (const VectorisedSampler& rate : {vectorised(wave_rate), VectorisedSampler{}}) {
    const ReferencePtr r = sampled_reference(vectorised(wave), rate, o);
    for (double t : {0.0, 1.3, kPeriod, 2.5 * kPeriod, 7.1 * kPeriod + 0.2}) {
      EXPECT_NEAR(r->value(t), wave(t), 1e-13) << t;
      EXPECT_NEAR(r->derivative(t), wave_rate(t), rate ? 1e-13 : 1e-10) << t;
    }
    EXPECT_EQ(r->tail().kind, ReferenceTail::Kind::kPeriodic);
  }
}

TEST(SampledReference, ConstantAfterHoldsTheEndValueWithZeroRate) {
  SampledReferenceOptions o;
  o.tail = {ReferenceTail::Kind::kConstantAfter, 2.0};
  o.field = "reference";
  const ReferencePtr r = sampled_reference(vectorised(bump), {}, o);
  EXPECT_NEAR(r->value(1.0), bump(1.0), 1e-14);
  EXPECT_NEAR(r->derivative(1.0), bump_rate(1.0), 1e-11);
  EXPECT_NEAR(r->value(5.0), bump(2.0), 1e-14);
  EXPECT_EQ(r->derivative(5.0), 0.0);
}

TEST(SampledReference, UnboundedCoversTheRequestedEnd) {
  SampledReferenceOptions o;
  o.field = "reference";
  EXPECT_THROW(sampled_reference(vectorised(wave), {}, o), InputError);  // nothing to cover
  o.end = 10;
  const ReferencePtr r = sampled_reference(vectorised(wave), {}, o);
  EXPECT_NEAR(r->value(9.9), wave(9.9), 1e-13);
}

TEST(SampledReference, NonPositiveValuesAreInputErrors) {
  SampledReferenceOptions o;
  o.tail = {ReferenceTail::Kind::kPeriodic, kPeriod};
  o.field = "reference";
  try {
    sampled_reference(vectorised([](double t) { return std::sin(t); }), {}, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "reference.y");
  }
}

}  // namespace
}  // namespace yieldtrack
