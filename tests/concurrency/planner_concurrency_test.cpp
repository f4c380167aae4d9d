// Planning on 4 threads at once: every solve gives the serial plan exactly
// (Ipopt over the sequential MUMPS crashed when two solves overlapped).
#include <gtest/gtest.h>

#include "tests/concurrency/parallel.h"
#include <yieldtrack/planner/planner.h>

namespace yieldtrack {
namespace {

constexpr int kPlannerThreads = 4;

PlanRequest startup(int i) {
  PlanRequest r;
  r.kind = PlanKind::kTransition;
  r.from = 1.0;
  r.to = 2.0 + 0.25 * (i % 2);
  r.objective = PlanObjectiveType::kMargin;
  r.horizon = 5.0;
  r.knots = 8;
  return r;
}

struct Plan {
  bool ok = false;
  double margin = 0, sup_ratio = 0;
  std::vector<double> samples;
};

Plan plan(int i) {
  const PlannedReference planned = plan_reference(startup(i), 1.0, 0.5, 1.5);
  Plan p{planned.summary.ok, planned.summary.margin, planned.summary.sup_ratio, {}};
  if (planned.reference)
    for (int j = 0; j <= 50; ++j) p.samples.push_back(planned.reference->value(0.1 * j));
  return p;
}

TEST(PlannerConcurrency, FourThreadsPlanExactlyAsOne) {
  const std::function<Plan(int)> job = plan;
  const auto serial = testing::run_serially(2 * kPlannerThreads, job);
  const auto parallel = testing::run_in_parallel(kPlannerThreads, 2 * kPlannerThreads, job);
  for (int i = 0; i < 2 * kPlannerThreads; ++i) {
    ASSERT_TRUE(serial[i].ok) << i;
    EXPECT_EQ(parallel[i].ok, serial[i].ok) << i;
    EXPECT_EQ(parallel[i].margin, serial[i].margin) << i;
    EXPECT_EQ(parallel[i].sup_ratio, serial[i].sup_ratio) << i;
    EXPECT_EQ(parallel[i].samples, serial[i].samples) << i;
  }
  // The two requests differ, and so do their plans: equality above is not vacuous.
  EXPECT_NE(serial[0].samples, serial[1].samples);
}

}  // namespace
}  // namespace yieldtrack
