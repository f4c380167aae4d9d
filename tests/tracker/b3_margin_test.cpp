// The memo of B3 margins: what it returns is what b3_margin computes, for a
// sigma asked once, again, and after it was forgotten; a certificate uses a
// memo only for the equilibrium it belongs to (another plant's memo would
// give another plant's margin); and a certificate through a memo equals the
// one computed without it.
#include <gtest/gtest.h>

#include "tests/tracker/paper_example.h"
#include <yieldtrack/model/references.h>
#include <yieldtrack/model/validity.h>
#include <yieldtrack/tracker/b3_margin.h>
#include <yieldtrack/tracker/certificate.h>

namespace yieldtrack {
namespace {

void expect_same(const B3Margin& a, const B3Margin& b) {
  EXPECT_EQ(a.sigma, b.sigma);
  EXPECT_EQ(a.lambda, b.lambda);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.error_bound, b.error_bound);
  EXPECT_EQ(a.cells, b.cells);
}

std::shared_ptr<const Equilibrium> plant_equilibrium(double mortality = 0.1) {
  return std::make_shared<const Equilibrium>(Equilibrium::compute(testing::paper_model(mortality)));
}

TEST(B3MarginMemo, ReturnsWhatB3MarginComputesAskedOnceAgainAndAfterForgetting) {
  const auto eq = plant_equilibrium();
  const B3MarginMemo memo(eq, 2);
  const std::vector<double> sigmas{0.1, 0.3, 0.2};
  for (double sigma : sigmas) expect_same(memo.at(sigma), b3_margin(*eq, sigma));
  for (double sigma : sigmas) expect_same(memo.at(sigma), b3_margin(*eq, sigma));  // 0.1 forgotten
  const B3Margin m = memo.at(0.3);
  EXPECT_TRUE(m.holds());
  EXPECT_GT(m.cells, 0);
  EXPECT_GT(m.error_bound, 0.0);
  EXPECT_LT(b3_margin(*eq, 0.3).value, b3_margin(*eq, 0.4).value);  // e^{sigma a} grows
}

Certificate certificate_with(const Equilibrium& eq, const B3MarginMemo* memo) {
  const ValidityReport validity =
      check_validity(PolynomialTransitionReference(1, 3, 5), eq.dilution(), 0.5, 1.5);
  CertificateModel model = certificate_model(eq);
  model.b3_margins = memo;
  return compute_certificate(model, certificate_reference(validity), ControllerGains{});
}

TEST(B3MarginMemo, ACertificateThroughItEqualsOneWithoutAndIgnoresAnotherPlantsMemo) {
  const auto eq = plant_equilibrium();
  const B3MarginMemo memo(eq);
  const Certificate direct = certificate_with(*eq, nullptr);
  ASSERT_TRUE(direct.valid);
  for (int call = 0; call < 2; ++call) {  // computed, then remembered
    const Certificate c = certificate_with(*eq, &memo);
    EXPECT_EQ(c.rate, direct.rate);
    EXPECT_EQ(c.parameters.sigma, direct.parameters.sigma);
    EXPECT_EQ(c.parameters.lambda, direct.parameters.lambda);
    EXPECT_EQ(c.weighted_b3_integral, direct.weighted_b3_integral);
    EXPECT_EQ(c.b3_quadrature_error_bound, direct.b3_quadrature_error_bound);
  }
  // A memo of another plant (mu = 0.3: other k~, other integral) is not used.
  const B3MarginMemo other(plant_equilibrium(0.3));
  const double sigma = direct.parameters.sigma;
  ASSERT_NE(other.at(sigma).value, b3_margin(*eq, sigma).value);
  const Certificate c = certificate_with(*eq, &other);
  EXPECT_EQ(c.weighted_b3_integral, direct.weighted_b3_integral);
  EXPECT_EQ(c.rate, direct.rate);
}

}  // namespace
}  // namespace yieldtrack
