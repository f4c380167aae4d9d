// The Galerkin steady-state bias (tracker/galerkin_bias.h) against two
// independent facts: the exact (characteristics) plant held at D = D* tends
// to Pi(x0) (conservation: Pi(x[t]) = Pi(x0) exp(int (D* - D))), and the
// Galerkin output itself, run for long, tends to the limit computed from the
// eigenvectors.
#include <gtest/gtest.h>

#include <cmath>

#include "galerkin_models.h"
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/galerkin_bias.h>
#include <yieldtrack/tracker/galerkin_plant.h>

namespace yieldtrack {
namespace {

constexpr double kLong = 60.0;

// A = 3, mu = 0.2 + 0.3a, k = 4a^2 e^{-a}, p = 0.5 + a^2/3 (no calibration).
testing::GalerkinCase aged_output_case() {
  ModelSpec spec;
  spec.age_max = 3.0;
  spec.mortality = {"0.2 + 0.3*a", {}, {}, "mortality"};
  spec.birth_kernel = {"4*a^2*exp(-a)", {}, {}, "birth_kernel"};
  spec.output_weight = {"0.5 + a^2/3", {}, {}, "output_weight"};
  spec.dilution_min = 0.0;
  spec.dilution_max = 5.0;
  AgeModel model = build_model(spec);
  Equilibrium equilibrium = Equilibrium::compute(model);
  Spectrum spectrum = compute_spectrum(equilibrium);
  return {model, equilibrium, spectrum, [](double a) { return 0.2 * a + 0.15 * a * a; }};
}

struct Limits {
  double exact_at_end, galerkin_at_end, projection;
  GalerkinBias bias;
  std::optional<std::string> warning;
};

Limits limits(const testing::GalerkinCase& c, const AgeFunction& x0, int pairs) {
  const CharacteristicsPlant exact(c.equilibrium, x0, kLong);
  const GalerkinPlant galerkin(c.equilibrium, c.spectrum, x0, kLong, {"paper", pairs});
  const double pi = c.equilibrium.projection([&](double a) { return x0(a); });
  return {exact.free_output(kLong), galerkin.free_output(kLong), pi, galerkin_bias(galerkin, pi),
          galerkin_bias_warning(galerkin, pi)};
}

TEST(GalerkinBias, GeneralModelConvergesToTheWrongSteadyStateAndIsFlagged) {
  const testing::GalerkinCase c = aged_output_case();
  const AgeFunction x0 = testing::compatible_profile(c, "exp(-a)", "a*(3-a)");
  const Limits l = limits(c, x0, 2);
  EXPECT_NEAR(l.exact_at_end / l.projection, 1.0, 1e-8);              // the exact limit is Pi(x0)
  EXPECT_NEAR(l.galerkin_at_end / l.bias.galerkin_limit, 1.0, 1e-6);  // Galerkin's own limit
  EXPECT_NEAR(l.bias.relative, std::abs(l.galerkin_at_end / l.exact_at_end - 1.0), 1e-6);
  EXPECT_GT(l.bias.relative, 1e-3);
  ASSERT_TRUE(l.warning.has_value());
  EXPECT_NE(l.warning->find("steady-state bias"), std::string::npos) << *l.warning;
}

TEST(GalerkinBias, PaperExampleHasNoBiasWarning) {
  const testing::GalerkinCase c = testing::paper_case();
  const AgeFunction x0 = testing::compatible_profile(c, "exp(-1.3*a)", "a*(2-a)");
  const Limits l = limits(c, x0, 2);
  EXPECT_NEAR(l.bias.relative, std::abs(l.galerkin_at_end / l.exact_at_end - 1.0), 1e-8);
  EXPECT_LT(l.bias.relative, 1e-3);
  EXPECT_FALSE(l.warning.has_value());
}

}  // namespace
}  // namespace yieldtrack
