// Open-loop schedules against closed forms: from x0 = y0 x* of the simulated
// model the free output is h = y0, so y = y0 exp(-int_0^t (D - D*_plant)).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/tracker/paper_example.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/upwind_plant.h>

namespace yieldtrack {
namespace {

using testing::kBounds;

AgeFunction scaled_equilibrium(const Equilibrium& eq, double y0) {
  return AgeFunction::callable([eq, y0](double a) { return y0 * eq.profile(a); }, "y0 x*");
}

ControllerOptions open_loop(AgeFunction dilution) {
  ControllerOptions c;
  c.open_loop = OpenLoopOptions{std::move(dilution), false};
  return c;
}

TEST(OpenLoop, FormulaScheduleGivesTheClosedFormOutput) {
  Equilibrium eq = Equilibrium::compute(testing::paper_model());
  CharacteristicsPlant plant(eq, scaled_equilibrium(eq, 2.0), 10);
  ConstantReference ref(2.0);
  ControllerOptions c = open_loop(AgeFunction::formula("1 + 0.3*sin(t)", {}, "dilution", "t"));
  ClosedLoopResult run = simulate_closed_loop(plant, ref, c, kBounds, {10, 0.01, 1e-11});
  double dstar = eq.dilution(), worst = 0;
  for (std::size_t i = 0; i < run.t.size(); ++i) {
    double t = run.t[i], integral = (1 - dstar) * t + 0.3 * (1 - std::cos(t));
    worst = std::max(worst, std::abs(run.y[i] / (2.0 * std::exp(-integral)) - 1));
    EXPECT_NEAR(run.dilution[i], 1 + 0.3 * std::sin(t), 1e-12);
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(OpenLoop, TableScheduleIsClippedToTheBounds) {
  Equilibrium eq = Equilibrium::compute(testing::paper_model());
  CharacteristicsPlant plant(eq, scaled_equilibrium(eq, 1.0), 4);
  ConstantReference ref(1.0);
  // D = 2 for t < 1 (clipped to 1.5), then 0.7 for t in (2, 4], linear in between.
  ControllerOptions c = open_loop(AgeFunction::table({0, 1, 2, 4}, {2, 2, 0.7, 0.7}, "dilution"));
  ClosedLoopResult run = simulate_closed_loop(plant, ref, c, kBounds, {4, 0.01, 1e-11});
  // int_0^4 clip(D) - D*: 1.5 on [0, 1]; the clipped ramp on [1, 2]: D = 2 - 1.3 (t - 1)
  // reaches 1.5 at t = 1 + 0.5/1.3; then 0.7 on [2, 4].
  double s = 0.5 / 1.3, ramp = 1.5 * s + (1 - s) * (1.5 + 0.7) / 2;
  double integral = 1.5 + ramp + 0.7 * 2 - 4 * eq.dilution();
  EXPECT_NEAR(run.y.back(), std::exp(-integral), 1e-9);
  EXPECT_DOUBLE_EQ(run.dilution[50], 1.5);
}

TEST(OpenLoop, ReferenceScheduleDriftsOnAWrongPlantWhileFeedbackConverges) {
  AgeModel planning = testing::paper_model();
  Equilibrium plan_eq = Equilibrium::compute(planning);
  AgeModel wrong = testing::paper_model(0.15, false);  // mortality 50 % higher
  Equilibrium plant_eq = Equilibrium::compute(wrong);
  auto ref = std::make_shared<PolynomialTransitionReference>(1, 3, 5);
  ControllerOptions c = open_loop(reference_dilution(ref, plan_eq.dilution()));
  ClosedLoopOptions options{30, 0.01, 1e-11};
  // Right plant: open loop tracks exactly.
  CharacteristicsPlant right_plant(plan_eq, scaled_equilibrium(plan_eq, 1.0), 30);
  ClosedLoopResult exact = simulate_closed_loop(right_plant, *ref, c, kBounds, options);
  for (std::size_t i = 0; i < exact.t.size(); i += 100) {
    EXPECT_NEAR(exact.log_error[i], 0.0, 1e-9) << exact.t[i];
  }
  // Wrong plant: ln(y / y_ref) = (D*_plant - D*_plan) t exactly.
  CharacteristicsPlant wrong_plant(plant_eq, scaled_equilibrium(plant_eq, 1.0), 30);
  ClosedLoopResult drift = simulate_closed_loop(wrong_plant, *ref, c, kBounds, options);
  double slope = plant_eq.dilution() - plan_eq.dilution();
  ASSERT_LT(slope, -0.02);
  for (std::size_t i = 0; i < drift.t.size(); i += 100) {
    EXPECT_NEAR(drift.log_error[i], slope * drift.t[i], 1e-8) << drift.t[i];
  }
  // The observer runs passively in open loop and still finds the plant's D*.
  EXPECT_NEAR(drift.z2.back(), plant_eq.dilution(), 1e-3);
  ControllerOptions feedback;
  ClosedLoopResult fb = simulate_closed_loop(wrong_plant, *ref, feedback, kBounds, options);
  EXPECT_LT(std::abs(fb.log_error.back()), 1e-4);
  EXPECT_GT(std::abs(drift.log_error.back()), 0.5);
}

TEST(OpenLoop, UpwindPlantApproachesTheClosedFormAtFirstOrder) {
  AgeModel model = testing::paper_model();
  Equilibrium eq = Equilibrium::compute(model);
  ConstantReference ref(1.0);
  ControllerOptions c = open_loop(AgeFunction::formula("1 + 0.3*sin(t)", {}, "dilution", "t"));
  double integral = (1 - eq.dilution()) * 5 + 0.3 * (1 - std::cos(5.0));
  std::vector<double> errors;
  for (int cells : {200, 400, 800}) {
    UpwindPlant plant(model, scaled_equilibrium(eq, 1.0), {cells, 1.0});
    ClosedLoopResult run = simulate_closed_loop(plant, ref, c, kBounds, {5, 0.01, 1e-11});
    errors.push_back(std::abs(run.y.back() / std::exp(-integral) - 1));
  }
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 1.0, 0.2);
  EXPECT_NEAR(std::log2(errors[1] / errors[2]), 1.0, 0.2);
}

TEST(OpenLoop, UnresolvedReferenceScheduleIsAnInputError) {
  Equilibrium eq = Equilibrium::compute(testing::paper_model());
  CharacteristicsPlant plant(eq, scaled_equilibrium(eq, 1.0), 2);
  ConstantReference ref(1.0);
  ControllerOptions c;
  c.open_loop.emplace().from_reference = true;  // no schedule yet: unresolved
  EXPECT_THROW(simulate_closed_loop(plant, ref, c, kBounds, {2, 0.01, 1e-10}), InputError);
}

}  // namespace
}  // namespace yieldtrack
