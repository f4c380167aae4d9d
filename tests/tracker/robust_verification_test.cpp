// The closed loop over an uncertainty box against the runs of its plants
// made one at a time in the test: the worst final error, the latest settling
// time and the harvest range are the extremes of those runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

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

}  // namespace
}  // namespace yieldtrack
