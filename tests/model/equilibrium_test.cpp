// D* and the equilibrium objects against closed forms.
#include "model/equilibrium.h"

#include <gtest/gtest.h>

#include <cmath>

#include "paper_model.h"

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
