// Sensitivities of ln <p, u[t]> by differences of the exact plant, against
// the closed form of the linear-chain model (tests/identify/identify_models.h):
// both schemes within 1e-6 relative, at interior points and on a bound
// (one-sided stencils); the plant's own g and D* against the closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/identify/identify_models.h"
#include <yieldtrack/identify/free_output_model.h>
#include <yieldtrack/identify/sensitivity.h>

namespace yieldtrack {
namespace {

const std::vector<double> kTimes{0.25, 0.5, 1, 2, 3, 4};

double relative_error(double value, double exact) {
  return std::abs(value - exact) / std::max(std::abs(exact), 1e-12);
}

void expect_sensitivities(const FitSpec& spec, const testing::LinearChain& truth,
                          DifferenceScheme scheme) {
  const FreeOutputModel model(spec, {kTimes}, {4.0});
  const Eigen::Vector4d theta(truth.b, truth.m, truth.c, truth.r);
  const Sensitivities s = log_output_sensitivities(model, theta, scheme);
  for (std::size_t i = 0; i < kTimes.size(); ++i) {
    const std::vector<double> exact = truth.gradient(kTimes[i]);
    for (int j = 0; j < 4; ++j)
      EXPECT_LT(relative_error(s.jacobian[0](i, j), exact[j]), 1e-6)
          << spec.estimate[j].name << " at t = " << kTimes[i] << ": " << s.jacobian[0](i, j)
          << " vs " << exact[j];
  }
  EXPECT_LT(relative_error(s.dilution_gradient[0], 0.5 / std::sqrt(truth.b)), 1e-6);
  EXPECT_LT(relative_error(s.dilution_gradient[1], -1.0), 1e-6);
  EXPECT_EQ(s.dilution_gradient[2], 0.0);  // profile-only names do not move D*
}

TEST(Sensitivity, OutputAndEquilibriumMatchTheLinearChain) {
  const FitSpec spec = testing::linear_chain_spec();
  const FreeOutputModel model(spec, {kTimes}, {4.0});
  const testing::LinearChain truth{4, 1, 1.5, 3};
  const FreeOutputModel::Prediction p = model.evaluate(Eigen::Vector4d(4, 1, 1.5, 3));
  EXPECT_NEAR(p.dilution, 1.0, 1e-10);  // D* = sqrt(b) - m
  for (std::size_t i = 0; i < kTimes.size(); ++i)
    EXPECT_NEAR(p.log_output[0][i], truth.g(kTimes[i]), 1e-8) << kTimes[i];
}

TEST(Sensitivity, CentralDifferencesWithinOneInAMillion) {
  expect_sensitivities(testing::linear_chain_spec(), {4, 1, 1.5, 3}, DifferenceScheme::kCentral);
}

TEST(Sensitivity, RichardsonDifferencesWithinOneInAMillion) {
  expect_sensitivities(testing::linear_chain_spec(), {4, 1, 1.5, 3}, DifferenceScheme::kRichardson);
}

TEST(Sensitivity, OneSidedOnTheBoundsWithinOneInAMillion) {
  FitSpec spec = testing::linear_chain_spec();
  spec.estimate[0].lower = 4;  // b on its lower bound: a forward stencil
  spec.estimate[3].upper = 3;  // r on its upper bound: a backward stencil
  for (DifferenceScheme scheme : {DifferenceScheme::kCentral, DifferenceScheme::kRichardson})
    expect_sensitivities(spec, {4, 1, 1.5, 3}, scheme);
}

TEST(Sensitivity, FixedParametersGiveZeroColumns) {
  const FitSpec spec = testing::linear_chain_spec();
  const FreeOutputModel model(spec, {kTimes}, {4.0});
  const Sensitivities s = log_output_sensitivities(
      model, Eigen::Vector4d(4, 1, 1.5, 3), DifferenceScheme::kCentral, {true, false, true, false});
  EXPECT_EQ(s.jacobian[0].col(1).norm(), 0.0);
  EXPECT_EQ(s.jacobian[0].col(3).norm(), 0.0);
  EXPECT_GT(s.jacobian[0].col(0).norm(), 0.1);
}

}  // namespace
}  // namespace yieldtrack
