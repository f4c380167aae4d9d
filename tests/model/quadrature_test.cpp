// Composite Gauss-Legendre: exactness, breakpoints, running integrals.
#include <gtest/gtest.h>

#include <cmath>

#include <yieldtrack/model/quadrature.h>

namespace yieldtrack {
namespace {

Eigen::VectorXd apply(const QuadratureRule& rule, double (*f)(double)) {
  return rule.nodes.unaryExpr(f);
}

TEST(Quadrature, ExactForPolynomialsOfDegree2NMinus1) {
  for (int points : {2, 5, 10, 20}) {
    const QuadratureRule rule = gauss_legendre_rule(-1.0, 2.0, 1, points);
    Eigen::VectorXd f = rule.nodes.array().pow(2 * points - 1);
    const double exact = (std::pow(2.0, 2 * points) - 1.0) / (2 * points);
    EXPECT_NEAR(rule.integrate(f), exact, 1e-13 * std::abs(exact)) << points;
  }
}

TEST(Quadrature, BreakpointsMakeKinksExact) {
  // |a - 0.3| on [0, 1]: exact 0.29, with a panel edge at the kink.
  const QuadratureRule split = gauss_legendre_rule(0.0, 1.0, 3, 10, {0.3});
  const QuadratureRule plain = gauss_legendre_rule(0.0, 1.0, 3, 10);
  auto kink = [](double a) { return std::abs(a - 0.3); };
  EXPECT_NEAR(split.integrate(split.nodes.unaryExpr(kink)), 0.29, 1e-15);
  EXPECT_GT(std::abs(plain.integrate(plain.nodes.unaryExpr(kink)) - 0.29), 1e-6);
  EXPECT_EQ(split.panel_count(), 4);
}

TEST(Quadrature, RunningIntegralsAreSpectrallyAccurate) {
  const QuadratureRule rule = gauss_legendre_rule(0.0, 2.0, 4, 20);
  const Eigen::VectorXd f = apply(rule, [](double a) { return std::cos(3 * a); });
  const Eigen::VectorXd c = rule.cumulative(f), t = rule.tail(f);
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const double a = rule.nodes[i];
    EXPECT_NEAR(c[i], std::sin(3 * a) / 3, 1e-15);
    EXPECT_NEAR(t[i], (std::sin(6.0) - std::sin(3 * a)) / 3, 1e-15);
  }
}

TEST(Quadrature, PanelInterpolantValuesAndIntegrals) {
  const QuadratureRule rule = gauss_legendre_rule(0.0, 2.0, 4, 20, {0.7});
  const Eigen::VectorXd f = apply(rule, [](double a) { return std::exp(-a) * a; });
  const PanelInterpolant p(rule, f);
  for (double a : {0.0, 0.1234, 0.7, 1.5, 2.0}) {
    EXPECT_NEAR(p(a), std::exp(-a) * a, 1e-14);
    EXPECT_NEAR(p.integral(a), 1 - (1 + a) * std::exp(-a), 1e-15);
    EXPECT_NEAR(p.derivative(a), (1 - a) * std::exp(-a), 1e-11);  // n^2 eps at the ends
  }
  const PanelInterpolant q = PanelInterpolant::linear_combination(2.0, p, -1.0, p);
  EXPECT_NEAR(q(0.9), p(0.9), 1e-15);
}

// A jump at the breakpoint 0.7: each panel's ends are its own one-sided limits.
TEST(Quadrature, PanelEndsAreOneSidedLimits) {
  auto f = [](double a) { return (a < 0.7 ? 1.0 : 2.0) * std::exp(-a); };
  const QuadratureRule rule = gauss_legendre_rule(0.0, 2.0, 4, 20, {0.7});
  const PanelInterpolant p(rule, apply(rule, f));
  int at_jump = 0;
  for (int j = 0; j < rule.panel_count(); ++j) {
    const double lo = rule.edges[j], hi = rule.edges[j + 1];
    const double inside = 1e-9 * (hi - lo);
    EXPECT_NEAR(p.panel_start(j), f(lo + inside), 1e-8) << j;
    EXPECT_NEAR(p.panel_end(j), f(hi - inside), 1e-8) << j;
    if (hi == 0.7) {
      ++at_jump;
      EXPECT_NEAR(p.panel_end(j), std::exp(-0.7), 1e-14);
      EXPECT_NEAR(p.panel_start(j + 1), 2 * std::exp(-0.7), 1e-14);
    }
  }
  EXPECT_EQ(at_jump, 1);
}

TEST(Quadrature, UnsupportedPointCountIsAnError) {
  EXPECT_FALSE(gauss_legendre_supported(9));
  EXPECT_TRUE(gauss_legendre_supported(20));
  EXPECT_ANY_THROW(gauss_legendre_rule(0.0, 1.0, 1, 9));
  EXPECT_ANY_THROW(gauss_legendre_rule(1.0, 0.0, 1, 10));
}

}  // namespace
}  // namespace yieldtrack
