// Cross-library: every planned example reference is tracked to convergence by
// the paper's controller on the exact (characteristics) plant, through the
// tracker's verify_tracking, after a round trip through the reference JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/plan_json.h>
#include <yieldtrack/io/reference_json.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack {
namespace {

const std::filesystem::path kPlans =
    std::filesystem::path(YIELDTRACK_SOURCE_DIR) / "examples" / "planner";

class PlanTracking : public ::testing::TestWithParam<std::string> {};

TEST_P(PlanTracking, PlannedReferenceIsTrackedOnTheExactPlant) {
  const io::PlanSpec spec = io::load_plan_file(kPlans / (GetParam() + ".json"));
  const PlannedReference planned = io::plan_from_spec(spec);
  ASSERT_TRUE(planned.summary.ok) << planned.summary.full_report();
  const auto file = std::filesystem::temp_directory_path() / ("yieldtrack_" + GetParam() + ".json");
  io::write_reference_file(file, planned);

  Scenario scenario;
  scenario.model = spec.model;
  scenario.reference = io::load_reference_file(file);
  std::filesystem::remove(file);
  // Start at equilibrium with a 20 % offset from the reference, observer guess D_min.
  scenario.initial_profile.equilibrium_output = 1.2 * scenario.reference->value(0.0);
  scenario.plant.plant = "characteristics";
  const double T = scenario.reference->tail().time;
  scenario.simulation.horizon = std::max(20.0, 4 * T);
  scenario.simulation.output_step = 0.02;
  scenario.metrics.max_after = {0.0, 0.5 * scenario.simulation.horizon,
                                0.9 * scenario.simulation.horizon};
  const VerificationResult result = verify_tracking(scenario);
  EXPECT_TRUE(result.validity.in_class) << result.validity.message;
  EXPECT_NEAR(result.validity.sup_ratio, planned.summary.sup_ratio, 1e-9);
  const auto& after = result.metrics.max_abs_log_error_after;
  ASSERT_EQ(after.size(), 3u);
  EXPECT_GT(after[0].second, 0.1);   // it started off the reference
  EXPECT_LT(after[1].second, 1e-2);  // and converged
  // Between 0.5 H and 0.9 H the error decays exponentially: with the default
  // gains the sharp asymptotic rate is min(|Re s1|, gamma, observer) = 2 on
  // the paper's model; half of it is a safe bound, down to the plant's accuracy:
  // at the default tolerance 1e-11 the exact plant's y is within about 1e-9 of
  // a run at 1e-13 over these horizons (the global error of the solver), so
  // the error stops decaying there.
  const double span = after[2].first - after[1].first;
  EXPECT_LT(after[2].second, std::max(after[1].second * std::exp(-1.0 * span), 1e-8));
  EXPECT_LT(after[2].second, 1e-3);
  std::printf("%s: max|ln(y/y_ref)| after t = %.1f: %.3g, after t = %.1f: %.3g\n",
              GetParam().c_str(), after[1].first, after[1].second, after[2].first, after[2].second);
}

INSTANTIATE_TEST_SUITE_P(Examples, PlanTracking,
                         ::testing::Values("startup_min_time", "startup_margin", "periodic_harvest",
                                           "seasonal_demand"));

// The closed loop on the exact plant of `model` from equilibrium at y0, with
// the largest |ln(y/y_ref)| reported after 0 and after `settled`.
Scenario exact_plant_scenario(const AgeModel& model, ReferencePtr reference, double y0,
                              double horizon, double settled) {
  Scenario scenario;
  scenario.model = model;
  scenario.reference = std::move(reference);
  scenario.initial_profile.equilibrium_output = y0;
  scenario.plant.plant = "characteristics";
  scenario.simulation.horizon = horizon;
  scenario.simulation.output_step = 0.02;
  scenario.metrics.max_after = {0.0, settled};
  return scenario;
}

// A robust plan (equilibrium_interval [0.85, 1.15]) is tracked on plants whose
// D* is anywhere in the interval (the paper's model recalibrated), while the
// controller knows only D_min, D_max.
TEST(RobustPlanTracking, TrackedOnPlantsAcrossItsInterval) {
  io::PlanSpec spec = io::load_plan_file(kPlans / "startup_min_time.json");
  spec.request.equilibrium_interval = std::make_pair(0.85, 1.15);
  const PlannedReference planned = io::plan_from_spec(spec);
  ASSERT_TRUE(planned.summary.ok) << planned.summary.full_report();
  const io::Json model_json = io::read_json_file(kPlans / "../paper/model.json");
  for (double d_star : {0.85, 1.0, 1.15}) {
    ModelSpec plant_spec = io::parse_model_spec(model_json, "model");
    plant_spec.calibrate->equilibrium_dilution = d_star;
    // Validity judged for this plant's D*.
    const Scenario scenario =
        exact_plant_scenario(build_model(plant_spec), planned.reference, 1.3, 25.0, 15.0);
    const VerificationResult result = verify_tracking(scenario);
    EXPECT_NEAR(result.plant_dilution, d_star, 1e-9);
    EXPECT_TRUE(result.validity.in_class) << d_star << ": " << result.validity.message;
    EXPECT_GT(std::min(result.validity.margin_lower, result.validity.margin_upper), 0.05 - 1e-6);
    EXPECT_LT(result.metrics.max_abs_log_error_after[1].second, 1e-4) << d_star;
  }
}

// A plan with an uncertainty box (startup_robust.json: k0 in [2.9, 3.1], m1
// in [0.45, 0.55]) is in class Y for each vertex plant (judged by
// check_validity with that plant's own D*) and tracked there to
// |ln(y/y_ref)| < 1e-6 at the end; the nominal plan of the same request
// leaves class Y for at least one of them.
TEST(RobustPlanTracking, BoxPlanIsTrackedOnEveryVertexPlant) {
  const io::PlanSpec spec = io::load_plan_file(kPlans / "startup_robust.json");
  ASSERT_TRUE(spec.uncertainty);
  const PlannedReference robust = io::plan_from_spec(spec);
  ASSERT_TRUE(robust.summary.ok) << robust.summary.full_report();
  io::PlanSpec nominal_spec = spec;
  nominal_spec.uncertainty.reset();
  const PlannedReference nominal = io::plan_from_spec(nominal_spec);
  ASSERT_TRUE(nominal.summary.ok);
  bool nominal_leaves = false;
  for (const Constants& vertex : box_vertices(*spec.uncertainty)) {
    Scenario scenario =
        exact_plant_scenario(model_at(spec.model, vertex), robust.reference, 1.2, 30.0, 29.0);
    const VerificationResult result = verify_tracking(scenario);
    const std::string plant = plant_text(*spec.uncertainty, vertex);
    EXPECT_TRUE(result.validity.in_class) << plant << ": " << result.validity.message;
    EXPECT_LT(result.metrics.max_abs_log_error_after[1].second, 1e-6) << plant;
    scenario.reference = nominal.reference;
    scenario.metrics.max_after = {0.0};
    scenario.allow_invalid_reference = true;  // judged, then run anyway
    nominal_leaves |= !verify_tracking(scenario).validity.in_class;
  }
  EXPECT_TRUE(nominal_leaves);
}

}  // namespace
}  // namespace yieldtrack
