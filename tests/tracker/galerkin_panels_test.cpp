// PanelRule: spectral differentiation, tail and cumulative integrals on composite
// Gauss-Legendre panels, against closed forms.
#include "tracker/galerkin_panels.h"

#include <gtest/gtest.h>

#include <cmath>

namespace yieldtrack {
namespace {

TEST(GalerkinPanels, DifferentiatesSmoothFunctions) {
  const PanelRule rule(0.0, 2.0, 8, 20, {});
  const Eigen::VectorXd a = rule.nodes();
  const Eigen::VectorXd f = (3.0 * a.array()).sin() * (-0.7 * a.array()).exp();
  const Eigen::VectorXd exact =
      (3.0 * (3.0 * a.array()).cos() - 0.7 * (3.0 * a.array()).sin()) * (-0.7 * a.array()).exp();
  EXPECT_LT((rule.derivative(f) - exact).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_NEAR(rule.weights().sum(), 2.0, 1e-14);
}

TEST(GalerkinPanels, TailIntegralOfAnExponential) {
  const PanelRule rule(0.0, 2.0, 8, 20, {});
  const std::complex<double> s(-2.0, 4.4);
  const Eigen::VectorXcd f = (-s * rule.nodes().cast<std::complex<double>>().array()).exp();
  const Eigen::VectorXcd tail = rule.tail_integral(f);
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const std::complex<double> exact = (std::exp(-s * rule.nodes()(i)) - std::exp(-2.0 * s)) / s;
    EXPECT_LT(std::abs(tail(i) - exact), 1e-12 * std::abs(exact) + 1e-14) << i;
  }
}

// int_0^a of a function with a kink at a breakpoint (0.7): closed form on both sides.
TEST(GalerkinPanels, CumulativeIntegralAcrossAKink) {
  const PanelRule rule(0.0, 2.0, 4, 12, {0.7});
  const Eigen::VectorXd a = rule.nodes();
  const Eigen::VectorXd f = (a.array() - 0.7).abs() * (1.5 * a.array()).cos();
  const Eigen::VectorXd integral = rule.rule().cumulative(f);
  // F(x) = int (x - 0.7) cos(1.5 x) dx = (x - 0.7) sin(1.5 x) / 1.5 + cos(1.5 x) / 2.25
  auto F = [](double x) { return (x - 0.7) * std::sin(1.5 * x) / 1.5 + std::cos(1.5 * x) / 2.25; };
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double x = a(i);
    const double exact = x < 0.7 ? F(0.0) - F(x) : F(0.0) - 2 * F(0.7) + F(x);
    EXPECT_NEAR(integral(i), exact, 1e-13) << x;
  }
}

// A kink at a breakpoint: panels split there, so |a - 0.7| is differentiated exactly.
TEST(GalerkinPanels, BreakpointsSplitPanels) {
  const PanelRule rule(0.0, 2.0, 4, 6, {0.7, 1.0, 3.0});
  EXPECT_EQ(rule.size(), 6 * 5);  // [0, .5, .7, 1, 1.5, 2]
  const Eigen::VectorXd a = rule.nodes();
  const Eigen::VectorXd f = (a.array() - 0.7).abs();
  const Eigen::VectorXd slope = rule.derivative(f);
  for (Eigen::Index i = 0; i < a.size(); ++i)
    EXPECT_NEAR(slope(i), a(i) < 0.7 ? -1.0 : 1.0, 1e-12) << a(i);
  const double a0 = a(0);  // int_{a0}^{2} |a - 0.7| da
  EXPECT_NEAR(rule.tail_integral(f.cast<std::complex<double>>())(0).real(),
              0.5 * 0.7 * 0.7 + 0.5 * 1.3 * 1.3 - (0.7 * a0 - 0.5 * a0 * a0), 1e-12);
}

}  // namespace
}  // namespace yieldtrack
