// GalerkinPlant, basis "paper" (phi1 = x0, x*, cos/sin pairs), against the
// renewal-equation reference (tests/tracker/galerkin_renewal.h), closed forms
// and a direct evaluation of the residual.
#include <gtest/gtest.h>

#include <cstdio>

#include "galerkin_models.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/galerkin_plant.h>

namespace yieldtrack {
namespace {

using testing::GalerkinCase;

using testing::kGrid;
using testing::kHorizon;

using testing::galerkin_paper;
// A smooth compatible profile: e^{-1.3 a} + beta a (2 - a).
const AgeFunction& smooth_profile() {
  static const AgeFunction x0 =
      testing::compatible_profile(galerkin_paper(), "exp(-1.3*a)", "a*(2-a)");
  return x0;
}
const std::vector<double>& reference() {
  static const std::vector<double> y = testing::renewal_reference(
      testing::renewal_problem(galerkin_paper(), smooth_profile()), kGrid, kHorizon);
  return y;
}

GalerkinPlant plant(const AgeFunction& x0, int pairs, const GalerkinCase& c = galerkin_paper()) {
  return GalerkinPlant(c.equilibrium, c.spectrum, x0, kHorizon, {"paper", pairs});
}

TEST(GalerkinPaper, ReferenceAgreesWithTheCharacteristicsPlant) {
  const CharacteristicsPlant exact(galerkin_paper().equilibrium, smooth_profile(), kHorizon);
  EXPECT_LT(testing::max_relative_error(exact, reference(), 2.0, kGrid), 1e-6);
}

TEST(GalerkinPaper, TwoPairsAgreeWithExactWithin1e3) {
  const GalerkinPlant g = plant(smooth_profile(), 2);
  EXPECT_EQ(g.dimension(), 6);
  EXPECT_LT(testing::max_relative_error(g, reference(), 2.0, kGrid), 1e-3);
  EXPECT_TRUE(g.warnings().empty());
}

TEST(GalerkinPaper, ErrorDecreasesWithThePairs) {
  double previous = 1.0;
  for (int pairs = 0; pairs <= 3; ++pairs) {
    const double error =
        testing::max_relative_error(plant(smooth_profile(), pairs), reference(), 2.0, kGrid);
    std::printf("paper basis, %d pairs: max relative error %.3e\n", pairs, error);
    EXPECT_LT(error, 0.8 * previous) << pairs << " pairs";
    previous = error;
  }
}

TEST(GalerkinPaper, StartsExactlyAtX0AndEndsNearPi) {
  const GalerkinPlant g = plant(smooth_profile(), 2);
  const QuadratureRule& rule = galerkin_paper().equilibrium.rule();
  double output = 0;
  for (Eigen::Index i = 0; i < rule.nodes.size(); ++i)
    output += rule.weights(i) * smooth_profile()(rule.nodes(i));  // p = 1
  EXPECT_NEAR(g.free_output(0.0), output, 1e-12);
  const double pi =
      galerkin_paper().equilibrium.projection([](double a) { return smooth_profile()(a); });
  EXPECT_NEAR(g.free_output(kHorizon), pi, 1e-4 * pi);
  EXPECT_NEAR(reference().back(), pi, 1e-7 * pi);
}

TEST(GalerkinPaper, EigenvaluesAreTheRootsPlusOneSpurious) {
  const double dstar = galerkin_paper().equilibrium.dilution();
  for (int pairs = 0; pairs <= 3; ++pairs) {
    const GalerkinPlant g = plant(smooth_profile(), pairs);
    ASSERT_EQ(g.eigenvalues().size(), std::size_t(2 + 2 * pairs));
    std::vector<std::complex<double>> targets{dstar};
    for (int k = 0; k < pairs; ++k) {
      const std::complex<double> s = galerkin_paper().spectrum.roots[1 + 2 * k];
      targets.push_back(dstar + s);
      targets.push_back(dstar + std::conj(s));
    }
    for (std::complex<double> target : targets) {
      const bool found = std::any_of(g.eigenvalues().begin(), g.eigenvalues().end(), [&](auto& e) {
        return !e.spurious && std::abs(e.value - target) < 1e-9;
      });
      EXPECT_TRUE(found) << pairs << " pairs, D* + s = " << target;
    }
    const auto spurious = std::count_if(g.eigenvalues().begin(), g.eigenvalues().end(),
                                        [](auto& e) { return e.spurious; });
    EXPECT_EQ(spurious, 1);
    for (auto& e : g.eigenvalues()) {  // on this example: stable and faster than every true mode
      if (e.spurious) {
        EXPECT_LT(e.value.real() - dstar, galerkin_paper().spectrum.roots[1].real());
      }
    }
    EXPECT_LT(g.invariance_defect(), 1e-9);
  }
}

// For constant mu, e^{-c a} is an eigenfunction of -d/da - mu (eigenvalue c - mu);
// the weak form then reproduces it exactly, with residual 0, even though it
// violates the boundary condition (the paper's own x0 is of this kind).
TEST(GalerkinPaper, ExponentialProfileIsAnExactEigenfunction) {
  const AgeFunction x0 = AgeFunction::formula("exp(-1.3*a)", {}, "initial_profile");
  const GalerkinPlant g = plant(x0, 2);
  for (auto& e : g.eigenvalues()) {
    if (e.spurious) {
      EXPECT_NEAR(std::abs(e.value - 1.2), 0.0, 1e-9);
    }
  }
  for (double t : {0.0, 1.0, 5.0}) EXPECT_LT(g.free_residual_relative(t), 1e-9) << t;
  ASSERT_EQ(g.warnings().size(), 2u);
  EXPECT_NE(g.warnings()[0].find("boundary condition"), std::string::npos);
  EXPECT_NE(g.warnings()[1].find("unstable"), std::string::npos);
}

// r(t)^2 = int R^2 with R = d/dt x~ + d/da x~ + mu x~ in the scaled frame
// (D = D* there), evaluated from weights(t) and trial functions rebuilt here
// with finite differences in t and for x0'.
TEST(GalerkinPaper, ResidualMatchesDirectEvaluation) {
  const GalerkinPlant g = plant(smooth_profile(), 2);
  const double dstar = galerkin_paper().equilibrium.dilution(), A = 2.0;
  auto trial = [&](double a, double h) {  // values (h = 0) or derivatives
    Eigen::VectorXd phi(6);
    const auto& x0 = smooth_profile();
    const double xs = galerkin_paper().equilibrium.profile(a);
    phi(0) = h == 0 ? x0(a) : (x0(a + h) - x0(a - h)) / (2 * h);
    phi(1) = h == 0 ? xs : -(dstar + 0.1) * xs;
    for (int k = 0; k < 2; ++k) {
      const std::complex<double> z =
          -galerkin_paper().spectrum.roots[1 + 2 * k];  // sigma + j omega
      const std::complex<double> f = std::exp(z * a) * xs;
      const std::complex<double> v = h == 0 ? f : (z - dstar - 0.1) * f;
      phi(2 + 2 * k) = v.real();
      phi(3 + 2 * k) = v.imag();
    }
    return phi;
  };
  for (double t : {0.0, 0.4, 1.5}) {
    const double dt = 1e-5;
    const Eigen::VectorXd before = g.weights(std::max(0.0, t - dt));
    const Eigen::VectorXd rate = (g.weights(t + dt) - before) / (t + dt - std::max(0.0, t - dt));
    const Eigen::VectorXd now = g.weights(t);
    double r2 = 0, x2 = 0;
    const int n = 4000;
    for (int i = 0; i <= n; ++i) {
      const double a = A * i / n, w = (i == 0 || i == n ? 0.5 : 1.0) * A / n;
      const double h = std::min({1e-5, a, A - a});
      const Eigen::VectorXd phi = trial(a, 0), slope = trial(a, h > 0 ? h : 1e-9);
      const double R = slope.dot(now) + phi.dot(rate + dstar * now) + 0.1 * phi.dot(now);
      r2 += w * R * R;
      x2 += w * phi.dot(now) * phi.dot(now);
    }
    EXPECT_NEAR(g.free_residual(t), std::sqrt(r2), 1e-4 * std::sqrt(r2)) << t;
    EXPECT_NEAR(g.free_residual_relative(t), std::sqrt(r2 / x2), 1e-4 * std::sqrt(r2 / x2)) << t;
  }
  EXPECT_GT(g.free_residual(0.0), 1e-3);
  EXPECT_LT(g.free_residual(5.0), 1e-9 * g.free_residual(0.0));
}

// The series on a closed loop's output grid (0.01 apart, a last uneven step, a repeated
// time) against one evaluation per time.
TEST(GalerkinPaper, ResidualSeriesMatchesSingleEvaluations) {
  const GalerkinPlant g = plant(smooth_profile(), 2);
  std::vector<double> times;
  for (int i = 0; i <= 700; ++i) times.push_back(0.01 * i);
  times.push_back(7.004);
  times.push_back(7.004);
  times.push_back(7.5);
  const GalerkinPlant::ResidualSeries series = g.free_residuals(times);
  ASSERT_EQ(series.absolute.size(), times.size());
  ASSERT_EQ(series.relative.size(), times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double r = g.free_residual(times[i]), q = g.free_residual_relative(times[i]);
    EXPECT_NEAR(series.absolute[i], r, 1e-12 * r + 1e-18) << times[i];
    EXPECT_NEAR(series.relative[i], q, 1e-12 * q + 1e-18) << times[i];
  }
}

TEST(GalerkinPaper, ProfileInTheSpanDropsPhi1) {
  const Equilibrium& e = galerkin_paper().equilibrium;
  const AgeFunction x0 =
      AgeFunction::callable([&](double a) { return 2.0 * e.profile(a); }, "2 x*");
  const GalerkinPlant g = plant(x0, 2);
  EXPECT_EQ(g.dimension(), 5);
  ASSERT_EQ(g.warnings().size(), 1u);
  EXPECT_NE(g.warnings()[0].find("span"), std::string::npos);
  for (auto& ev : g.eigenvalues()) EXPECT_FALSE(ev.spurious);
  for (double t : {0.0, 0.7, 3.0, 20.0}) EXPECT_NEAR(g.free_output(t), 2.0, 1e-10) << t;
}

TEST(GalerkinPaper, ProfileNearlyInTheSpanIsAnInputError) {
  const Equilibrium& e = galerkin_paper().equilibrium;
  const AgeFunction x0 = AgeFunction::callable(
      [&](double a) { return e.profile(a) * (1.0 + 1e-7 * a); }, "x* (1 + 1e-7 a)");
  try {
    plant(x0, 2);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "initial_profile");
    EXPECT_NE(error.rule().find("modal"), std::string::npos);
  }
}

}  // namespace
}  // namespace yieldtrack
