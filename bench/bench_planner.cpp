// Planner timings (targets: periodic plan with 40 knot intervals
// < 100 ms, a transition < 50 ms), with Ipopt's iteration counts as counters.
// The paper's trial system: D* = 1, D in [0.5, 1.5].
#include <benchmark/benchmark.h>

#include <yieldtrack/planner/planner.h>

namespace yieldtrack {
namespace {

void run(benchmark::State& state, const PlanRequest& request) {
  PlanSummary summary;
  for (auto _ : state) {
    const PlannedReference planned = plan_reference(request, 1.0, 0.5, 1.5);
    summary = planned.summary;
    benchmark::DoNotOptimize(planned.reference.get());
  }
  if (!summary.ok) state.SkipWithError(summary.message.c_str());
  state.counters["ipopt_iterations"] = summary.iterations;
  state.counters["objective"] = summary.objective;
  state.counters["margin"] = summary.margin;
}

void BM_PeriodicHarvest(benchmark::State& state) {
  PlanRequest r;
  r.kind = PlanKind::kPeriodic;
  r.objective = PlanObjectiveType::kHarvest;
  r.horizon = 2.0;
  r.knots = static_cast<int>(state.range(0));
  r.y_min = 1.0, r.y_max = 3.0;
  r.margin = 0.02;
  r.weight = AgeFunction::formula("1+0.8*sin(2*pi*t/2)", {}, "objective.weight", "t");
  run(state, r);
}
BENCHMARK(BM_PeriodicHarvest)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

void BM_PeriodicDemand(benchmark::State& state) {
  PlanRequest r;
  r.kind = PlanKind::kPeriodic;
  r.objective = PlanObjectiveType::kDemand;
  r.horizon = 12.0;
  r.knots = static_cast<int>(state.range(0));
  r.y_min = 1.0, r.y_max = 3.0;
  r.margin = 0.05, r.slew = 0.5, r.smoothness = 1e-3;
  r.demand = AgeFunction::formula("2+0.6*sin(2*pi*t/12)+0.2*cos(2*pi*t/4)", {}, "d", "t");
  run(state, r);
}
BENCHMARK(BM_PeriodicDemand)->Arg(40)->Unit(benchmark::kMillisecond);

PlanRequest startup(PlanObjectiveType type, int knots) {
  PlanRequest r;
  r.kind = PlanKind::kTransition;
  r.objective = type;
  r.from = 1.0, r.to = 3.0;
  r.horizon = type == PlanObjectiveType::kMinTime ? 0.0 : 5.0;
  r.knots = knots;
  r.margin = type == PlanObjectiveType::kMargin ? 0.0 : 0.05;
  return r;
}

void BM_TransitionMinTime(benchmark::State& state) {
  run(state, startup(PlanObjectiveType::kMinTime, static_cast<int>(state.range(0))));
}
BENCHMARK(BM_TransitionMinTime)->Arg(16)->Arg(32)->Unit(benchmark::kMillisecond);

// Includes the shortest-duration pre-solve every fixed-duration transition runs.
void BM_TransitionMargin(benchmark::State& state) {
  run(state, startup(PlanObjectiveType::kMargin, static_cast<int>(state.range(0))));
}
BENCHMARK(BM_TransitionMargin)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace yieldtrack

BENCHMARK_MAIN();
