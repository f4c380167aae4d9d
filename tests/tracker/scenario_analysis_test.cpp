// A scenario's analysis carried across runs: a run and a certificate on the
// shared analysis equal, to the last bit, the ones verify_tracking and
// certify_scenario compute from scratch, for the scenario it was built for and
// for one with other gains; B3 is the plant's, as check_b3 finds it; one
// analysis per plant name, the same object for every caller.
#include <gtest/gtest.h>

#include <thread>

#include "tests/tracker/paper_example.h"
#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/tracker/scenario_analysis.h>

namespace yieldtrack {
namespace {

Scenario paper_scenario() {
  const testing::PaperLoop loop;
  Scenario s;
  s.model = loop.model;
  s.initial_profile.function = loop.x0;
  s.reference = std::make_shared<PolynomialTransitionReference>(1, 3, 5);
  s.simulation = ClosedLoopOptions(10, 0.05);
  return s;
}

void expect_same_run(const VerificationResult& a, const VerificationResult& b) {
  ASSERT_EQ(a.run.y.size(), b.run.y.size());
  for (std::size_t i = 0; i < a.run.y.size(); ++i) ASSERT_EQ(a.run.y[i], b.run.y[i]) << i;
  EXPECT_EQ(a.metrics.integral_squared_log_error, b.metrics.integral_squared_log_error);
  EXPECT_EQ(a.asymptotic_rate.value, b.asymptotic_rate.value);
  EXPECT_EQ(a.warnings, b.warnings);
}

TEST(ScenarioAnalysis, RunsAndCertificatesOnItEqualThoseComputedFromScratch) {
  Scenario s = paper_scenario();
  const ScenarioAnalysis analysis = analyse_scenario(s);
  for (double gamma : {2.0, 3.5}) {  // the scenario it was built for, and other gains
    s.controller.gains.gamma = gamma;
    const VerificationResult shared = verify_analysed(s, analysis);
    expect_same_run(shared, verify_tracking(s));
    const Certificate c = certify_verified(s, shared, analysis).certificate;
    const Certificate direct = certify_scenario(s).certificate;
    EXPECT_EQ(c.valid, direct.valid);
    EXPECT_EQ(c.rate, direct.rate);
    EXPECT_EQ(c.binding, direct.binding);
    EXPECT_EQ(c.weighted_b3_integral, direct.weighted_b3_integral);  // the memo's margin
    EXPECT_EQ(c.b3_quadrature_error_bound, direct.b3_quadrature_error_bound);
  }
  // The gains reach the shared analysis's runs: other gains, another run.
  const double y_fast = verify_analysed(s, analysis).run.y[40];
  s.controller.gains.gamma = 2.0;
  EXPECT_NE(verify_analysed(s, analysis).run.y[40], y_fast);
}

TEST(ScenarioAnalysis, B3IsThePlantsOwnAndLeftOutOnRequest) {
  const Scenario s = paper_scenario();
  const ScenarioAnalysis with = analyse_scenario(s);
  ASSERT_TRUE(with.with_b3 && with.with_b3->b3);
  const B3Check b3 = check_b3(*with.plant->simulated);
  EXPECT_EQ(with.with_b3->b3->ok, b3.ok);
  EXPECT_EQ(with.with_b3->b3->value, b3.value);
  EXPECT_EQ(with.with_b3->a3->ok, with.plant->assumptions->a3->ok);
  const ScenarioAnalysis without = analyse_scenario(s, false);
  EXPECT_EQ(without.with_b3, nullptr);
  // Without B3 in the analysis, the certificate checks it itself.
  const VerificationResult run = verify_analysed(s, without);
  EXPECT_EQ(certify_verified(s, run, without).certificate.rate,
            certify_scenario(s).certificate.rate);
}

TEST(ScenarioAnalysis, OneAnalysisPerPlantSharedByEveryCaller) {
  Scenario s = paper_scenario();
  const ScenarioAnalyses analyses;
  std::shared_ptr<const ScenarioAnalysis> first, second;
  std::thread a([&] { first = analyses.get(s); });
  std::thread b([&] { second = analyses.get(s); });
  a.join();
  b.join();
  EXPECT_EQ(first, second);
  s.plant.plant = "galerkin";
  const auto galerkin = analyses.get(s);
  EXPECT_NE(galerkin, first);
  EXPECT_EQ(galerkin->plant->plant->name(), "galerkin");
  EXPECT_EQ(first->plant->plant->name(), "characteristics");
  expect_same_run(verify_analysed(s, *galerkin), verify_tracking(s));
}

}  // namespace
}  // namespace yieldtrack
