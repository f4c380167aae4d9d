// The formula language on the example formulas: the double tape at one point
// and over 1000 points, the interval enclosure of a cell and the derivative's
// value (docs/performance.md has the side-by-side figures against the parser
// it replaced, measured before that parser was removed).
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include <yieldtrack/expr/parser.h>

namespace {

const std::map<std::string, double> kConstants{{"k0", 1.5}, {"mu", 0.1}};

const char* const kFormulas[] = {
    "k0 * a * (2 - a)",
    "exp(-1.3*a)",
    "1.24810534099089 * exp(-1.3 * a) + 0.0834207165420619 * a * (2 - a)",
    "1.25 * exp(-1.1 * a) * (1 + 0.3 * cos(3 * a))",
    "2+0.6*sin(2*pi*a/12)+0.2*cos(2*pi*a/4)",
};

yieldtrack::Expression formula(const benchmark::State& state) {
  return yieldtrack::parse_expression(kFormulas[state.range(0)], "a", kConstants);
}

void BM_TapePoint(benchmark::State& state) {
  const yieldtrack::Expression e = formula(state);
  double x = 0.37;
  for (auto _ : state) {
    benchmark::DoNotOptimize(e(x));
    x += 1e-9;
  }
}

void BM_TapeArray(benchmark::State& state) {
  const yieldtrack::Expression e = formula(state);
  std::vector<double> x(1000), y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 2.0 * static_cast<double>(i) / 1000;
  for (auto _ : state) {
    e.evaluate(x, y);
    benchmark::DoNotOptimize(y.data());
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}

void BM_Enclosure(benchmark::State& state) {
  const yieldtrack::Expression e = formula(state);
  double lo = 0.37;
  for (auto _ : state) {
    benchmark::DoNotOptimize(e.enclose({lo, lo + 0.01}));
    lo += 1e-9;
  }
}

void BM_DerivativePoint(benchmark::State& state) {
  const yieldtrack::Expression d = formula(state).derivative("a");
  double x = 0.37;
  for (auto _ : state) {
    benchmark::DoNotOptimize(d(x));
    x += 1e-9;
  }
}

void BM_Parse(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(formula(state));
}

}  // namespace

BENCHMARK(BM_TapePoint)->DenseRange(0, 4);
BENCHMARK(BM_TapeArray)->DenseRange(0, 4);
BENCHMARK(BM_Enclosure)->DenseRange(0, 4);
BENCHMARK(BM_DerivativePoint)->DenseRange(0, 4);
BENCHMARK(BM_Parse)->DenseRange(0, 4);
BENCHMARK_MAIN();
