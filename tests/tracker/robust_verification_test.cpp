// The closed loop over an uncertainty box against the runs of its plants
// made one at a time in the test: the worst final error, the latest settling
// time, the harvest range and the band of y are the extremes of those runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "paper_example.h"
#include <yieldtrack/model/references.h>
#include <yieldtrack/tracker/robust_verification.h>

namespace yieldtrack {
namespace {

TEST(RobustVerification, WorstFiguresAreTheExtremesOfThePlantsRuns) {
  Scenario scenario;
  scenario.model = testing::paper_model(0.1, false);
  scenario.reference = std::make_shared<PolynomialTransitionReference>(1.0, 3.0, 5.0);
  scenario.plant.plant = "characteristics";
  scenario.simulation.horizon = 15;
  Uncertainty u;
  u.constants = {{"k0", {1.95, 2.05}}, {"mu", {0.08, 0.12}}};
  BoxSampleOptions sample;
  sample.samples = 2, sample.threads = 2;
  const RobustVerification robust = verify_over_box(scenario, u, sample);
  ASSERT_EQ(robust.plants, 6);
  double worst = 0, latest = 0, lo = 1e300, hi = -1e300;
  for (const Constants& at : box_plants(u, 2, sample.seed)) {
    Scenario one = scenario;
    one.plant_model = model_at(scenario.model, at);
    const VerificationResult r = verify_tracking(one);
    worst = std::max(worst, std::abs(r.run.log_error.back()));
    ASSERT_TRUE(r.metrics.settling_time);
    latest = std::max(latest, *r.metrics.settling_time);
    lo = std::min(lo, r.production.harvest), hi = std::max(hi, r.production.harvest);
  }
  EXPECT_EQ(robust.worst_final_error, worst);
  ASSERT_TRUE(robust.worst_settling_time);
  EXPECT_EQ(*robust.worst_settling_time, latest);
  EXPECT_EQ(robust.harvest_lo, lo);
  EXPECT_EQ(robust.harvest_hi, hi);
  EXPECT_LT(robust.worst_final_error, 1e-3);  // every plant tracks it
  EXPECT_EQ(robust.in_class, 6);
  EXPECT_GT(hi, lo);  // the plants differ
  // A scenario with a box is not one plant: verify_tracking refuses it.
  Scenario boxed = scenario;
  boxed.uncertainty = u;
  EXPECT_THROW(verify_tracking(boxed), InputError);
}

Scenario band_scenario() {
  Scenario scenario;
  scenario.model = testing::paper_model(0.1, false);
  scenario.reference = std::make_shared<PolynomialTransitionReference>(1.0, 3.0, 5.0);
  scenario.plant.plant = "characteristics";
  scenario.simulation.horizon = 8;
  scenario.simulation.output_step = 0.05;
  return scenario;
}

// The band holds every sampled plant's y, computed one plant at a time here,
// at every output time, and touches it: y_min and y_max are the least and
// the largest of those runs. The nominal plant (mu = 0.1, k0 = 2.0004) is a
// vertex of this box, so the nominal y lies in the band too.
TEST(RobustVerification, BandHoldsEveryPlantsOutputAtEveryTime) {
  const Scenario scenario = band_scenario();
  Uncertainty u;
  u.constants = {{"k0", {2.0004, 2.1}}, {"mu", {0.1, 0.14}}};
  BoxSampleOptions sample;
  sample.samples = 3, sample.threads = 2;
  const RobustVerification robust = verify_over_box(scenario, u, sample);
  const VerificationResult nominal = verify_tracking(scenario);
  ASSERT_EQ(robust.t, nominal.run.t);
  ASSERT_EQ(robust.y_min.size(), robust.t.size());
  ASSERT_EQ(robust.y_max.size(), robust.t.size());
  std::vector<double> lo(robust.t.size(), 1e300), hi(robust.t.size(), -1e300);
  for (const Constants& at : box_plants(u, sample.samples, sample.seed)) {
    Scenario one = scenario;
    one.plant_model = model_at(scenario.model, at);
    const VerificationResult r = verify_tracking(one);
    ASSERT_EQ(r.run.t, robust.t);
    for (std::size_t k = 0; k < robust.t.size(); ++k) {
      EXPECT_LE(robust.y_min[k], r.run.y[k]) << "t = " << robust.t[k];
      EXPECT_GE(robust.y_max[k], r.run.y[k]) << "t = " << robust.t[k];
      lo[k] = std::min(lo[k], r.run.y[k]), hi[k] = std::max(hi[k], r.run.y[k]);
    }
  }
  EXPECT_EQ(robust.y_min, lo);  // no wider than the runs
  EXPECT_EQ(robust.y_max, hi);
  double widest = 0;
  for (std::size_t k = 0; k < robust.t.size(); ++k) {
    EXPECT_LE(robust.y_min[k], nominal.run.y[k] + 1e-12) << "t = " << robust.t[k];
    EXPECT_GE(robust.y_max[k], nominal.run.y[k] - 1e-12) << "t = " << robust.t[k];
    widest = std::max(widest, robust.y_max[k] - robust.y_min[k]);
  }
  EXPECT_GT(widest, 1e-3);  // the plants' outputs differ while the loop settles
}

// A box of zero width (lo = hi = the model's value) holds only the nominal
// plant: the band is the nominal y.
TEST(RobustVerification, BandOfAZeroWidthBoxIsTheNominalOutput) {
  const Scenario scenario = band_scenario();
  Uncertainty u;
  u.constants = {{"mu", {0.1, 0.1}}};
  BoxSampleOptions sample;
  sample.samples = 2;
  const RobustVerification robust = verify_over_box(scenario, u, sample);
  const VerificationResult nominal = verify_tracking(scenario);
  ASSERT_EQ(robust.t, nominal.run.t);
  for (std::size_t k = 0; k < robust.t.size(); ++k) {
    EXPECT_NEAR(robust.y_min[k], nominal.run.y[k], 1e-12) << "t = " << robust.t[k];
    EXPECT_NEAR(robust.y_max[k], nominal.run.y[k], 1e-12) << "t = " << robust.t[k];
  }
}

}  // namespace
}  // namespace yieldtrack
