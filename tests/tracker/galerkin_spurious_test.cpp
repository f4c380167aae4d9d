// The paper basis's spurious eigenvalue (from phi1 = x0) on models with
// age-dependent mortality: slow, or unstable in the frame scaled by e^{-D* t};
// the warning is raised and the Galerkin output is then far from the exact
// one, while the modal basis stays accurate after one age span. Plus the
// input validation of GalerkinPlant.
#include <gtest/gtest.h>

#include <cstdio>

#include "galerkin_models.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/galerkin_plant.h>

namespace yieldtrack {
namespace {

using testing::GalerkinCase;

using testing::kGrid;
using testing::kHorizon;

double spurious_rate(const GalerkinPlant& g, double dstar) {
  for (auto& e : g.eigenvalues())
    if (e.spurious) return e.value.real() - dstar;
  return std::nan("");
}

// mu = 0.1 + 2 a^2, k ~ a (2 - a); x0 = e^{-1.1 a} + e^{-10 a} + beta a (2 - a)
// (a young cohort on top of a near-equilibrium population), positive, compatible.
TEST(GalerkinSpurious, SlowSpuriousModeIsReportedAndWrong) {
  const GalerkinCase c = testing::aged_case();
  const AgeFunction x0 = testing::compatible_profile(c, "exp(-1.1*a) + exp(-10*a)", "a*(2-a)");
  const GalerkinPlant g(c.equilibrium, c.spectrum, x0, kHorizon, {"paper", 2});
  const double rate = spurious_rate(g, c.equilibrium.dilution());
  std::printf("aged model: spurious rate %.4f, slowest true mode Re s1 = %.4f\n", rate,
              c.spectrum.roots[1].real());
  EXPECT_LT(rate, 0.0);
  EXPECT_GT(rate, c.spectrum.roots[1].real());
  ASSERT_EQ(g.warnings().size(), 1u);
  EXPECT_NE(g.warnings()[0].find("slower than the slowest true mode"), std::string::npos);

  const std::vector<double> reference =
      testing::renewal_reference(testing::renewal_problem(c, x0), kGrid, kHorizon);
  const double paper_error = testing::max_relative_error(g, reference, 2.0, kGrid);
  const GalerkinPlant m(c.equilibrium, c.spectrum, x0, kHorizon, {"modal", 2});
  const double modal_error = testing::max_relative_error(m, reference, 2.0, kGrid, 4.0);
  std::printf("aged model: paper basis max error %.3e, modal basis (t >= 2A) %.3e\n", paper_error,
              modal_error);
  EXPECT_GT(paper_error, 0.1);
  EXPECT_LT(modal_error, 1e-5);
  EXPECT_TRUE(m.warnings().empty());
}

// mu = 0.1 + 2 a^2, k ~ a^4 (2 - a)^4 (births concentrated at a = 1);
// x0 = e^{-1.1 a} + e^{-40 a} + beta a^4 (2 - a)^4: the spurious mode grows.
TEST(GalerkinSpurious, UnstableSpuriousModeIsReportedAndDiverges) {
  const GalerkinCase c = testing::peaked_case();
  const AgeFunction x0 = testing::compatible_profile(c, "exp(-1.1*a) + exp(-40*a)", "a^4*(2-a)^4");
  const GalerkinPlant g(c.equilibrium, c.spectrum, x0, kHorizon, {"paper", 2});
  const double rate = spurious_rate(g, c.equilibrium.dilution());
  std::printf("peaked model: spurious rate %.4f\n", rate);
  EXPECT_GT(rate, 0.0);
  ASSERT_EQ(g.warnings().size(), 1u);
  EXPECT_NE(g.warnings()[0].find("unstable"), std::string::npos);
  const double pi = c.equilibrium.projection([&](double a) { return x0(a); });
  EXPECT_GT(g.free_output(kHorizon), 100.0 * pi);
  const GalerkinPlant m(c.equilibrium, c.spectrum, x0, kHorizon, {"modal", 2});
  EXPECT_NEAR(m.free_output(kHorizon), pi, 1e-10 * pi);
}

class GalerkinValidation : public ::testing::Test {
 protected:
  static const GalerkinCase& c() {
    static const GalerkinCase paper = testing::paper_case();
    return paper;
  }
  static InputError error_for(const AgeFunction& x0, const GalerkinOptions& options,
                              double horizon = 5.0) {
    try {
      GalerkinPlant(c().equilibrium, c().spectrum, x0, horizon, options);
    } catch (const InputError& error) {
      return error;
    }
    ADD_FAILURE() << "no InputError";
    return InputError("", "", "");
  }
  const AgeFunction x0 = testing::compatible_profile(c(), "exp(-1.3*a)", "a*(2-a)");
};

TEST_F(GalerkinValidation, NegativePairs) {
  const InputError e = error_for(x0, {"paper", -1});
  EXPECT_EQ(e.field(), "simulation.pairs");
  EXPECT_EQ(e.value(), "-1");
}

TEST_F(GalerkinValidation, MorePairsThanRoots) {
  std::size_t available = 0;
  for (auto s : c().spectrum.roots) available += s.imag() > 0;
  const int pairs = static_cast<int>(available) + 1;
  const InputError e = error_for(x0, {"modal", pairs});
  EXPECT_EQ(e.field(), "simulation.pairs");
  EXPECT_EQ(e.value(), std::to_string(pairs));
  EXPECT_NE(e.rule().find("only " + std::to_string(available)), std::string::npos) << e.what();
}

TEST_F(GalerkinValidation, UnknownBasis) {
  const InputError e = error_for(x0, {"fourier", 2});
  EXPECT_EQ(e.field(), "simulation.basis");
  EXPECT_NE(e.rule().find("modal"), std::string::npos);
}

TEST_F(GalerkinValidation, NonPositiveHorizon) {
  EXPECT_EQ(error_for(x0, {"paper", 2}, 0.0).field(), "simulation.horizon");
  EXPECT_EQ(error_for(x0, {"paper", 2}, std::nan("")).field(), "simulation.horizon");
}

TEST_F(GalerkinValidation, ZeroProfile) {
  EXPECT_EQ(error_for(AgeFunction::constant(0.0), {"paper", 2}).field(), "initial_profile");
  EXPECT_EQ(error_for(AgeFunction::constant(0.0), {"modal", 2}).field(), "initial_profile");
}

TEST_F(GalerkinValidation, ZeroPairsWork) {
  const GalerkinPlant g(c().equilibrium, c().spectrum, x0, 5.0, {"paper", 0});
  EXPECT_EQ(g.dimension(), 2);
  EXPECT_EQ(g.eigenvalues().size(), 2u);
}

}  // namespace
}  // namespace yieldtrack
