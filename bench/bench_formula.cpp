// Double evaluation of the example formulas: the expression tape
// (<yieldtrack/expr/expression.h>) against muparser 2.3.3 set up as
// yieldtrack used it (one parser per formula, the variable read through a
// pointer, Eval() per point), at one point and over 1000 points.
#include <benchmark/benchmark.h>
#include <muParser.h>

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

double minus(double v) { return -v; }
double plus(double v) { return v; }

struct Muparser {
  mu::Parser parser;
  double a = 0;
  explicit Muparser(const char* text) {
    parser.DefineInfixOprt("-", minus);
    parser.DefineInfixOprt("+", plus);
    parser.DefineVar("a", &a);
    parser.DefineConst("pi", 3.141592653589793);
    for (const auto& [name, value] : kConstants) parser.DefineConst(name, value);
    parser.SetExpr(text);
    parser.Eval();
  }
};

std::vector<double> ages(std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = 2.0 * static_cast<double>(i) / static_cast<double>(n);
  return x;
}

void BM_MuparserPoint(benchmark::State& state) {
  Muparser m(kFormulas[state.range(0)]);
  double x = 0.37;
  for (auto _ : state) {
    m.a = x;
    benchmark::DoNotOptimize(m.parser.Eval());
    x += 1e-9;
  }
}

void BM_TapePoint(benchmark::State& state) {
  const yieldtrack::Expression e =
      yieldtrack::parse_expression(kFormulas[state.range(0)], "a", kConstants);
  double x = 0.37;
  for (auto _ : state) {
    benchmark::DoNotOptimize(e(x));
    x += 1e-9;
  }
}

void BM_MuparserArray(benchmark::State& state) {
  Muparser m(kFormulas[state.range(0)]);
  const std::vector<double> x = ages(1000);
  std::vector<double> y(x.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      m.a = x[i];
      y[i] = m.parser.Eval();
    }
    benchmark::DoNotOptimize(y.data());
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}

void BM_TapeArray(benchmark::State& state) {
  const yieldtrack::Expression e =
      yieldtrack::parse_expression(kFormulas[state.range(0)], "a", kConstants);
  const std::vector<double> x = ages(1000);
  std::vector<double> y(x.size());
  for (auto _ : state) {
    e.evaluate(x, y);
    benchmark::DoNotOptimize(y.data());
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}

}  // namespace

BENCHMARK(BM_MuparserPoint)->DenseRange(0, 4);
BENCHMARK(BM_TapePoint)->DenseRange(0, 4);
BENCHMARK(BM_MuparserArray)->DenseRange(0, 4);
BENCHMARK(BM_TapeArray)->DenseRange(0, 4);
BENCHMARK_MAIN();
