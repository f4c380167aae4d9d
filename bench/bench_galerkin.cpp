// GalerkinPlant on the paper's example (A = 2, mu = 0.1, k = k0 a (2 - a),
// p = 1, D* = 1), x0 = make_compatible(e^{-1.3 a}), 2 pairs unless stated:
//   BM_GalerkinRun:        construction + h(t) on t = 0, 0.01, ..., 20 (2001 values)
//   BM_GalerkinConstruct:  construction only (M, N, eigen-decomposition, residual Gram)
//   BM_GalerkinOutput:     one h(t) evaluation
//   BM_GalerkinResidual:   one r_free(t) evaluation
// The equilibrium and spectrum (model objects) are computed once, outside the timing.
#include <benchmark/benchmark.h>

#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/tracker/galerkin_plant.h>

namespace {

using namespace yieldtrack;

struct Setup {
  Equilibrium equilibrium;
  Spectrum spectrum;
  AgeFunction x0;
};

const Setup& setup() {
  static const Setup s = [] {
    ModelSpec spec;
    spec.age_max = 2.0;
    spec.mortality = FunctionSpec{"0.1 + 0*a", {}, {}, "mortality"};
    spec.birth_kernel = FunctionSpec{"k0*a*(2-a)", {}, {}, "birth_kernel"};
    spec.output_weight = FunctionSpec{"1 + 0*a", {}, {}, "output_weight"};
    spec.constants = {{"k0", 2.0}};
    spec.dilution_min = 0.5;
    spec.dilution_max = 1.5;
    spec.calibrate = Calibration{"k0", 1.0};
    Equilibrium e = Equilibrium::compute(build_model(spec));
    Spectrum sp = compute_spectrum(e);
    AgeFunction x0 = make_compatible(e, AgeFunction::formula("exp(-1.3*a)", {}, "x0"));
    return Setup{e, sp, x0};
  }();
  return s;
}

GalerkinOptions options(const benchmark::State& state) {
  return {state.range(1) == 0 ? "paper" : "modal", static_cast<int>(state.range(0))};
}

void BM_GalerkinRun(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state) {
    const GalerkinPlant plant(s.equilibrium, s.spectrum, s.x0, 20.0, options(state));
    double sum = 0;
    for (int i = 0; i <= 2000; ++i) sum += plant.free_output(0.01 * i);
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_GalerkinRun)
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({1, 0})
    ->Args({3, 0})
    ->Unit(benchmark::kMillisecond);

void BM_GalerkinConstruct(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state) {
    const GalerkinPlant plant(s.equilibrium, s.spectrum, s.x0, 20.0, options(state));
    benchmark::DoNotOptimize(plant.dimension());
  }
}
BENCHMARK(BM_GalerkinConstruct)->Args({2, 0})->Args({2, 1})->Unit(benchmark::kMicrosecond);

void BM_GalerkinOutput(benchmark::State& state) {
  const Setup& s = setup();
  const GalerkinPlant plant(s.equilibrium, s.spectrum, s.x0, 20.0, options(state));
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plant.free_output(t));
    t = t < 20.0 ? t + 0.01 : 0.0;
  }
}
BENCHMARK(BM_GalerkinOutput)->Args({2, 0});

void BM_GalerkinResidual(benchmark::State& state) {
  const Setup& s = setup();
  const GalerkinPlant plant(s.equilibrium, s.spectrum, s.x0, 20.0, options(state));
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plant.free_residual(t));
    t = t < 20.0 ? t + 0.01 : 0.0;
  }
}
BENCHMARK(BM_GalerkinResidual)->Args({2, 0});

}  // namespace

BENCHMARK_MAIN();
