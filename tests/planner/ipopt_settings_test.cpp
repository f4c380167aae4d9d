// The Ipopt options yieldtrack sets to save linear solves (planner/ipopt_adapter.h,
// docs/planner.md "Solver options") against Ipopt's own defaults: on every
// kind of plan objective both configurations reach the same optimum to the
// solver's tolerance. Ipopt's defaults take a different path (least-squares
// multipliers, other pivot ordering, refinement on every solve, larger
// barrier start, a larger MUMPS workspace), so the agreement is a check by a
// second solve.
#include <gtest/gtest.h>

#include <cmath>

#include "planner/ipopt_adapter.h"
#include <yieldtrack/planner/plan_problem.h>

namespace yieldtrack {
namespace {

IpoptSettings ipopt_defaults() {
  IpoptSettings s;
  s.min_refinement_steps = 1, s.constraint_multiplier_init_max = 1000;
  s.mumps_pivot_order = 7, s.barrier_init = 0.1, s.mumps_mem_percent = 1000;
  return s;
}

// The paper's start-up 1 -> 3 with margin 0.05: |v'| <= 0.45.
PlanProblemSpec startup(PlanObjectiveType type) {
  PlanProblemSpec spec;
  spec.objective = type;
  spec.slope_lower = -0.45, spec.slope_upper = 0.45;
  spec.log_lower = 0, spec.log_upper = std::log(3.0);
  spec.log_ends = std::make_pair(0.0, std::log(3.0));
  return spec;
}

void expect_same_optimum(const PlanProblem& problem, double min_time_barrier = 0.1) {
  IpoptSettings ours;
  ours.barrier_init = min_time_barrier;
  const IpoptOutcome fast = solve_with_ipopt(problem, ours);
  const IpoptOutcome reference = solve_with_ipopt(problem, ipopt_defaults());
  ASSERT_TRUE(fast.converged) << fast.status;
  ASSERT_TRUE(reference.converged) << reference.status;
  const double a = problem.objective_value(fast.x), b = problem.objective_value(reference.x);
  EXPECT_NEAR(a, b, 1e-7 * (1 + std::abs(b)));
}

TEST(IpoptSettings, MinTimeStartUpReachesTheDefaultsOptimum) {
  PlanProblemSpec spec = startup(PlanObjectiveType::kMinTime);
  spec.start_extra = 3.0;
  expect_same_optimum(PlanProblem(BsplineBasis::clamped(5, 16, 1.0), spec), 1e-2);
  spec.slew = 1.0, spec.smoothness = 1e-3;  // quadratic slew rows and the T^-3 term
  expect_same_optimum(PlanProblem(BsplineBasis::clamped(3, 12, 1.0), spec), 1e-2);
}

// The start-up min-time problem of the test below.
PlanProblem startup_min_time() {
  PlanProblemSpec spec = startup(PlanObjectiveType::kMinTime);
  spec.start_extra = 3.0;
  return PlanProblem(BsplineBasis::clamped(5, 16, 1.0), spec);
}

// Two settings solve the problem in the same iterations to the same bits.
void expect_same_solve(const PlanProblem& problem, const IpoptSettings& first,
                       const IpoptSettings& second) {
  const IpoptOutcome a = solve_with_ipopt(problem, first), b = solve_with_ipopt(problem, second);
  ASSERT_TRUE(a.converged) << a.status;
  EXPECT_EQ(a.iterations, b.iterations);
  ASSERT_EQ(a.x.size(), b.x.size());
  for (Eigen::Index i = 0; i < a.x.size(); ++i) EXPECT_EQ(a.x[i], b.x[i]) << "x[" << i << "]";
}

// MUMPS's workspace decides how much memory it reserves, not a number it
// computes: with Ipopt's default workspace the start-up takes the same
// iterations to the same bits.
TEST(IpoptSettings, MumpsWorkspaceChangesNoNumber) {
  IpoptSettings ours;
  ours.barrier_init = 1e-2;
  IpoptSettings wide = ours;
  wide.mumps_mem_percent = 1000;
  expect_same_solve(startup_min_time(), ours, wide);
}

TEST(IpoptSettings, MarginAndHarvestTransitionsReachTheDefaultsOptimum) {
  PlanProblemSpec margin = startup(PlanObjectiveType::kMargin);
  margin.slope_lower = -0.5, margin.slope_upper = 0.5;
  expect_same_optimum(PlanProblem(BsplineBasis::clamped(3, 16, 5.0), margin));
  PlanProblemSpec harvest = startup(PlanObjectiveType::kHarvest);
  harvest.smoothness = 1e-4;
  expect_same_optimum(PlanProblem(BsplineBasis::clamped(3, 16, 5.0), harvest));
}

TEST(IpoptSettings, PeriodicHarvestAndDemandReachTheDefaultsOptimum) {
  PlanProblemSpec harvest;
  harvest.objective = PlanObjectiveType::kHarvest;
  harvest.slope_lower = -0.48, harvest.slope_upper = 0.48;
  harvest.log_lower = 0, harvest.log_upper = std::log(3.0);
  harvest.weight = AgeFunction::formula("1 + 0.8 * sin(pi * t)", {}, "weight", "t");
  expect_same_optimum(PlanProblem(BsplineBasis::periodic(3, 20, 2.0), harvest));
  PlanProblemSpec demand = harvest;
  demand.objective = PlanObjectiveType::kDemand;
  demand.weight = AgeFunction::constant(1.0);
  demand.demand = AgeFunction::formula("2 + 0.5 * sin(pi * t / 6)", {}, "demand", "t");
  demand.smoothness = 1e-3, demand.slew = 0.5;
  expect_same_optimum(PlanProblem(BsplineBasis::periodic(3, 40, 12.0), demand));
}

}  // namespace
}  // namespace yieldtrack
