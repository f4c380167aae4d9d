// GalerkinPlant, basis "modal" (x*, cos/sin pairs, x0 through the adjoint
// eigenfunctions): closed forms for eigenfunction profiles, Pi(x0) exactly,
// biorthogonality, and convergence in the pairs after one age span.
#include <gtest/gtest.h>

#include <cstdio>

#include "galerkin_models.h"
#include <yieldtrack/tracker/galerkin_plant.h>

namespace yieldtrack {
namespace {

using Complex = std::complex<double>;
using testing::GalerkinCase;

using testing::kGrid;
using testing::kHorizon;

using testing::galerkin_paper;

GalerkinPlant modal(const AgeFunction& x0, int pairs, const GalerkinCase& c = galerkin_paper()) {
  return GalerkinPlant(c.equilibrium, c.spectrum, x0, kHorizon, {"modal", pairs});
}

// <p, e^{-s a} x*> by a fine Gauss-Legendre rule of its own (p = 1).
Complex output_of_mode(const Equilibrium& e, Complex s) {
  const QuadratureRule rule = gauss_legendre_rule(0.0, 2.0, 64, 20);
  Complex sum = 0;
  for (Eigen::Index i = 0; i < rule.nodes.size(); ++i)
    sum += rule.weights(i) * std::exp(-s * rule.nodes(i)) * e.profile(rule.nodes(i));
  return sum;
}

TEST(GalerkinModal, EquilibriumProfileGivesAConstantOutput) {
  const Equilibrium& e = galerkin_paper().equilibrium;
  const AgeFunction x0 = AgeFunction::callable([&](double a) { return e.profile(a); }, "x*");
  const GalerkinPlant g = modal(x0, 2);
  EXPECT_EQ(g.dimension(), 5);
  EXPECT_TRUE(g.warnings().empty());
  EXPECT_LT(g.initial_representation_error(), 1e-12);
  for (double t : {0.0, 0.3, 1.9, 7.0, 20.0}) {
    EXPECT_NEAR(g.free_output(t), 1.0, 1e-12) << t;
    EXPECT_LT(g.free_residual(t), 1e-12) << t;
  }
  for (auto& ev : g.eigenvalues()) EXPECT_FALSE(ev.spurious);
}

// x0 = x* (1 + eps cos(omega a) e^{sigma a}) = x* + eps Re phi_s (s = s_1) is a
// combination of eigenfunctions, compatible by construction; the exact scaled
// output is h(t) = 1 + eps Re(e^{s t} <p, phi_s>).
TEST(GalerkinModal, EigenfunctionProfileIsExact) {
  const Equilibrium& e = galerkin_paper().equilibrium;
  const Complex s = galerkin_paper().spectrum.roots[1];
  const double eps = 0.01;
  const AgeFunction x0 = AgeFunction::callable(
      [&](double a) { return e.profile(a) * (1.0 + eps * std::exp(-s * a).real()); }, "mode");
  const Complex p_phi = output_of_mode(e, s);
  for (const char* basis : {"modal", "paper"}) {
    const GalerkinPlant g(e, galerkin_paper().spectrum, x0, kHorizon, {basis, 2});
    EXPECT_EQ(g.dimension(), 5) << basis;  // paper: x0 is in the span, phi1 dropped
    for (double t : {0.0, 0.2, 1.0, 2.5, 6.0}) {
      const double exact = 1.0 + eps * (std::exp(s * t) * p_phi).real();
      EXPECT_NEAR(g.free_output(t), exact, 1e-11) << basis << " t = " << t;
      EXPECT_LT(g.free_residual_relative(t), 1e-10) << basis << " t = " << t;
    }
  }
}

// <pi_r, phi_s> = 0 for r != s: the coefficients of a pure mode are a unit vector.
TEST(GalerkinModal, AdjointCoefficientsAreBiorthogonal) {
  const Equilibrium& e = galerkin_paper().equilibrium;
  const Complex s = galerkin_paper().spectrum.roots[3];  // the second pair
  const AgeFunction x0 =
      AgeFunction::callable([&](double a) { return e.profile(a) * std::exp(-s * a).real(); }, "C2");
  const GalerkinPlant g = modal(x0, 2);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(5);
  expected(3) = 1.0;  // [x*, C1, S1, C2, S2]
  EXPECT_LT((g.initial_weights() - expected).norm(), 1e-11);
}

TEST(GalerkinModal, XstarCoefficientIsPiAndTheLimit) {
  const AgeFunction x0 = testing::compatible_profile(galerkin_paper(), "exp(-1.3*a)", "a*(2-a)");
  const double pi = galerkin_paper().equilibrium.projection([&](double a) { return x0(a); });
  for (int pairs = 0; pairs <= 3; ++pairs) {
    const GalerkinPlant g = modal(x0, pairs);
    EXPECT_NEAR(g.initial_weights()(0), pi, 1e-12 * pi) << pairs;
    EXPECT_NEAR(g.free_output(kHorizon), pi, 1e-12 * pi) << pairs;
  }
}

// After one age span the truncated eigen-expansion converges like the first
// omitted mode; before it, the modal series does not represent x0 well.
TEST(GalerkinModal, ConvergesInThePairsAfterOneAgeSpan) {
  const AgeFunction x0 = testing::compatible_profile(galerkin_paper(), "exp(-1.3*a)", "a*(2-a)");
  const std::vector<double> reference =
      testing::renewal_reference(testing::renewal_problem(galerkin_paper(), x0), kGrid, 10.0);
  double previous = 1.0;
  for (int pairs = 0; pairs <= 3; ++pairs) {
    const GalerkinPlant g = modal(x0, pairs);
    const double late = testing::max_relative_error(g, reference, 2.0, kGrid, 2.0);
    const double all = testing::max_relative_error(g, reference, 2.0, kGrid);
    std::printf(
        "modal basis, %d pairs: max relative error %.3e for t >= A, %.3e overall; "
        "representation error at t = 0: %.3e\n",
        pairs, late, all, g.initial_representation_error());
    EXPECT_LT(late, 0.5 * previous) << pairs;
    EXPECT_GT(all, 10.0 * late) << pairs;
    EXPECT_GT(g.initial_representation_error(), 1e-3) << pairs;
    previous = late;
  }
}

}  // namespace
}  // namespace yieldtrack
