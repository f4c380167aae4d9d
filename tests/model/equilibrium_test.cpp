// D* and the equilibrium objects against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "paper_model.h"
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {
namespace {

using testing::paper_spec;

TEST(Equilibrium, PaperCalibrationGivesK0AndUnitDilution) {
  AgeModel model = build_model(paper_spec());
  EXPECT_NEAR(model.constants.at("k0"), 2.00038, 2.00038 * 1e-5);
  Equilibrium e = Equilibrium::compute(model);
  EXPECT_NEAR(e.dilution(), 1.0, 1e-12);
  // The closed form of the calibration: 1 = k0 int a(2-a) e^{-1.1 a} da.
  const double r = 1.1, A = 2.0;
  // int_0^A a(A-a) e^{-r a} da = [A/r^2 - 2/r^3] + e^{-rA}[A/r^2 + 2/r^3]
  const double moment =
      A / (r * r) - 2 / (r * r * r) + std::exp(-r * A) * (A / (r * r) + 2 / (r * r * r));
  EXPECT_NEAR(model.constants.at("k0"), 1.0 / moment, 1e-12);
}

}  // namespace
}  // namespace yieldtrack

namespace yieldtrack {
namespace {

// Constant mortality mu, exponential kernel k = c e^{-b a} on [0, A]:
//   1 = c (1 - e^{-(D+mu+b) A}) / (D + mu + b).
double closed_form_residual(double d, double c, double b, double mu, double A) {
  const double r = d + mu + b;
  return c * (1 - std::exp(-r * A)) / r - 1;
}

TEST(Equilibrium, DilutionMatchesClosedFormForExponentialKernel) {
  const double c = 3.0, b = 0.7, mu = 0.2, A = 3.0;
  ModelSpec spec;
  spec.age_max = A;
  spec.mortality = testing::formula_spec("mu", "mortality");
  spec.birth_kernel = testing::formula_spec("c*exp(-b*a)", "birth_kernel");
  spec.output_weight = testing::formula_spec("1 + 0*a", "output_weight");
  spec.constants = {{"mu", mu}, {"c", c}, {"b", b}};
  Equilibrium e = Equilibrium::compute(build_model(spec));
  // The closed form solved independently by bisection.
  double lo = -5, hi = 10;
  for (int i = 0; i < 200; ++i) {
    double mid = 0.5 * (lo + hi);
    (closed_form_residual(mid, c, b, mu, A) > 0 ? lo : hi) = mid;
  }
  EXPECT_NEAR(e.dilution(), 0.5 * (lo + hi), 1e-12 * std::abs(lo));
  // Survival, tail and mean age in closed form.
  const double d = e.dilution(), r = d + mu + b;
  for (double a : {0.0, 0.37, 1.5, 2.9, 3.0}) {
    EXPECT_NEAR(e.cumulative_mortality(a), mu * a, 1e-14);
    EXPECT_NEAR(e.survival(a), std::exp(-(d + mu) * a), 1e-14);
    EXPECT_NEAR(e.kernel_tail(a), c * (std::exp(-r * a) - std::exp(-r * A)) / r, 1e-13);
  }
  const double mean = c * (1 / (r * r) - std::exp(-r * A) * (A / r + 1 / (r * r)));
  EXPECT_NEAR(e.mean_age(), mean, 1e-13);
  // <pi, x*> = mean / <p, S>, and Pi(x*) = 1.
  EXPECT_NEAR(e.projection([&](double a) { return e.profile(a); }), 1.0, 1e-13);
}

TEST(Equilibrium, CumulativeMortalityOfAgeDependentRate) {
  ModelSpec spec = testing::paper_spec(false);
  spec.mortality = testing::formula_spec("0.1 + 0.5*a^2", "mortality");
  Equilibrium e = Equilibrium::compute(build_model(spec));
  for (double a : {0.0, 0.01, 0.5, 1.234, 2.0})
    EXPECT_NEAR(e.cumulative_mortality(a), 0.1 * a + 0.5 * a * a * a / 3, 1e-14);
  const Eigen::VectorXd& m = e.cumulative_mortality_at_nodes();
  for (Eigen::Index i = 0; i < m.size(); i += 37) {
    const double a = e.rule().nodes[i];
    EXPECT_NEAR(m[i], 0.1 * a + 0.5 * a * a * a / 3, 1e-14);
  }
}

}  // namespace
}  // namespace yieldtrack

namespace yieldtrack {
namespace {

// k(a) = a on [0, 1], 2 - a on [1, 2]: as a formula and as a 3-point table.
TEST(Equilibrium, TablesAndFormulasAgree) {
  ModelSpec formula = testing::paper_spec(false);
  formula.birth_kernel = testing::formula_spec("3*(a < 1 ? a : 2 - a)", "birth_kernel");
  ModelSpec table = formula;
  table.birth_kernel = FunctionSpec{"", {0.0, 1.0, 2.0}, {0.0, 3.0, 0.0}, "birth_kernel"};
  table.mortality = FunctionSpec{"", {0.0, 2.0}, {0.1, 0.1}, "mortality"};
  const Equilibrium ef = Equilibrium::compute(build_model(formula));
  const Equilibrium et = Equilibrium::compute(build_model(table));
  EXPECT_NEAR(ef.dilution(), et.dilution(), 1e-13);
  EXPECT_NEAR(ef.mean_age(), et.mean_age(), 1e-13);
  EXPECT_NEAR(ef.adjoint(0.77), et.adjoint(0.77), 1e-13);
}

// The paper's kernel sampled on n nodes: D* converges like h^2 to the formula's.
TEST(Equilibrium, SampledTableConvergesQuadratically) {
  const Equilibrium exact = Equilibrium::compute(build_model(testing::paper_spec(false)));
  double previous = 0;
  for (int n : {11, 21, 41}) {
    ModelSpec spec = testing::paper_spec(false);
    FunctionSpec k{"", {}, {}, "birth_kernel"};
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * i / (n - 1);
      k.table_a.push_back(a);
      k.table_value.push_back(2.0 * a * (2 - a));
    }
    spec.birth_kernel = k;
    const double error =
        std::abs(Equilibrium::compute(build_model(spec)).dilution() - exact.dilution());
    if (previous > 0) {
      EXPECT_NEAR(previous / error, 4.0, 0.3) << n;
    }
    previous = error;
  }
}

TEST(Equilibrium, DerivedObjectsAreConsistent) {
  const Equilibrium e = Equilibrium::compute(build_model(testing::paper_spec()));
  const QuadratureRule& rule = e.rule();
  EXPECT_NEAR(rule.integrate(e.kernel_at_nodes()), 1.0, 1e-13);         // k~ is a density
  EXPECT_NEAR(rule.integrate(e.output_kernel_at_nodes()), 1.0, 1e-13);  // <p, x*> = 1
  for (Eigen::Index i = 0; i < rule.nodes.size(); i += 41) {
    const double a = rule.nodes[i];
    EXPECT_NEAR(e.kernel_tail(a), e.kernel_tail_at_nodes()[i], 1e-14);
    EXPECT_NEAR(e.adjoint(a), e.adjoint_at_nodes()[i], 1e-13);
    EXPECT_NEAR(e.profile(a), e.profile_at_nodes()[i], 1e-14);
  }
  EXPECT_NEAR(e.adjoint(0.0), 1.0, 1e-13);  // pi(0) = int k~ = 1
  EXPECT_NEAR(e.adjoint(2.0), 0.0, 1e-15);
  EXPECT_NEAR(e.projection([&](double a) { return 3.0 * e.profile(a); }), 3.0, 1e-12);
}

TEST(Equilibrium, NoDilutionForZeroKernel) {
  ModelSpec spec = testing::paper_spec(false);
  spec.birth_kernel = testing::formula_spec("0*a", "birth_kernel");
  EXPECT_THROW(Equilibrium::compute(build_model(spec)), InputError);
}

TEST(Equilibrium, CalibrationErrors) {
  ModelSpec spec = testing::paper_spec();
  spec.calibrate = Calibration{"k9", 1.0};
  EXPECT_THROW(build_model(spec), InputError);
  spec.calibrate = Calibration{"mu", 1.0};  // D* = 1 needs mu = ... reachable? k0 = 2: yes
  const AgeModel model = build_model(spec);
  EXPECT_NEAR(Equilibrium::compute(model).dilution(), 1.0, 1e-12);
}

}  // namespace
}  // namespace yieldtrack
