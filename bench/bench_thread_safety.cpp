// What thread safety costs: formula evaluation (a per-thread parser looked up
// per call) and quadrature rules (lock-free lookup of the reference rules),
// on 1 and 2 threads.
#include <benchmark/benchmark.h>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/quadrature.h>

namespace {

using yieldtrack::AgeFunction;

void BM_FormulaEvaluation(benchmark::State& state) {
  static const AgeFunction f =
      AgeFunction::formula("k0*a*(2-a)*exp(-mu*a)", {{"k0", 2.0}, {"mu", 0.1}}, "k");
  double a = 0, sum = 0;
  for (auto _ : state) {
    sum += f(a);
    a = a < 2 ? a + 1e-3 : 0;
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_FormulaEvaluation)->Threads(1)->Threads(2)->UseRealTime();

// Two formulas alternately: the per-thread cache's last-hit shortcut misses.
void BM_TwoFormulasAlternately(benchmark::State& state) {
  static const AgeFunction f = AgeFunction::formula("k0*a*(2-a)", {{"k0", 2.0}}, "k");
  static const AgeFunction g = AgeFunction::formula("exp(-mu*a)", {{"mu", 0.1}}, "mu");
  double a = 0, sum = 0;
  for (auto _ : state) {
    sum += f(a) + g(a);
    a = a < 2 ? a + 1e-3 : 0;
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_TwoFormulasAlternately)->Threads(1)->Threads(2)->UseRealTime();

void BM_ConstantFormula(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(AgeFunction::formula("mu", {{"mu", 0.1}}, "mortality"));
}
BENCHMARK(BM_ConstantFormula);

void BM_BuildFormula(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(AgeFunction::formula("k0*a*(2-a)", {{"k0", 2.0}}, "k"));
}
BENCHMARK(BM_BuildFormula);

// A small rule and one running integral: two reference-rule lookups per iteration.
void BM_QuadratureRuleAndCumulative(benchmark::State& state) {
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(2 * 10);
  for (auto _ : state) {
    const yieldtrack::QuadratureRule rule = yieldtrack::gauss_legendre_rule(0.0, 2.0, 2, 10);
    benchmark::DoNotOptimize(rule.cumulative(ones));
  }
}
BENCHMARK(BM_QuadratureRuleAndCumulative)->Threads(1)->Threads(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
