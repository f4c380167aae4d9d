// Closed-loop cost on the paper's transition (1 -> 3 over 5, horizon 20,
// output step 0.01, compatible perturbed initial profile):
//   characteristics (exact plant, default grid, ~1e-9 in y),
//   galerkin with 2 pairs (closed-form propagation),
//   upwind baseline at the cell count that reaches 1e-4 relative in y against
//   the exact plant (found at start-up, first-order extrapolation then checked).
// Every benchmark carries its accuracy as the counter rel_error_y: the largest
// relative error in y against a much finer exact run (48 steps per unit age,
// tolerance 1e-13). closed_loop/characteristics_reused_plant is a closed loop
// alone on a plant precomputed once (what a gain or reference sweep pays per
// case); plant/characteristics is the precompute alone.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>

#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/galerkin_plant.h>
#include <yieldtrack/tracker/upwind_plant.h>

namespace {

using namespace yieldtrack;

struct Setup {
  AgeModel model;
  Equilibrium eq;
  Spectrum spectrum;
  AgeFunction x0;
  PolynomialTransitionReference reference{1, 3, 5};
  ControllerOptions controller;
  DilutionBounds bounds{0.5, 1.5};
  ClosedLoopOptions options{20, 0.01, 1e-11};
  ClosedLoopResult truth;
  int upwind_cells = 0;
};

Setup& setup() {
  static Setup* s = [] {
    auto* s = new Setup;
    ModelSpec spec;
    spec.age_max = 2;
    spec.mortality = {"mu", {}, {}, "mortality"};
    spec.birth_kernel = {"k0*a*(2-a)", {}, {}, "birth_kernel"};
    spec.output_weight = {"1", {}, {}, "output_weight"};
    spec.constants = {{"mu", 0.1}, {"k0", 2}};
    spec.dilution_min = 0.5;
    spec.dilution_max = 1.5;
    spec.calibrate = Calibration{"k0", 1.0};
    s->model = build_model(spec);
    s->eq = Equilibrium::compute(s->model);
    s->spectrum = compute_spectrum(s->eq);
    s->x0 =
        make_compatible(s->eq, AgeFunction::formula("1.25*exp(-1.1*a)*(1+0.3*cos(3*a))", {}, "x0"));
    CharacteristicsPlant fine(s->eq, s->x0, 20, {48, 7, 8});
    ClosedLoopOptions tight = s->options;
    tight.tolerance = 1e-13;
    s->truth = simulate_closed_loop(fine, s->reference, s->controller, s->bounds, tight);
    return s;
  }();
  return *s;
}

double error_vs_truth(const ClosedLoopResult& run) {
  const ClosedLoopResult& truth = setup().truth;
  double worst = 0;
  for (std::size_t i = 0; i < truth.y.size(); ++i) {
    worst = std::max(worst, std::abs(run.y[i] / truth.y[i] - 1));
  }
  return worst;
}

ClosedLoopResult run_characteristics() {
  Setup& s = setup();
  CharacteristicsPlant plant(s.eq, s.x0, s.options.horizon);
  return simulate_closed_loop(plant, s.reference, s.controller, s.bounds, s.options);
}

ClosedLoopResult run_galerkin() {
  Setup& s = setup();
  GalerkinPlant plant(s.eq, s.spectrum, s.x0, s.options.horizon, {"paper", 2});
  return simulate_closed_loop(plant, s.reference, s.controller, s.bounds, s.options);
}

ClosedLoopResult run_upwind(int cells) {
  Setup& s = setup();
  UpwindPlant plant(s.model, s.x0, {cells, 1.0});
  return simulate_closed_loop(plant, s.reference, s.controller, s.bounds, s.options);
}

// First-order extrapolation from a coarse run, then grow by 10 % until 1e-4 is met.
int upwind_cells_for(double target) {
  int cells = 500;
  double error = error_vs_truth(run_upwind(cells));
  cells = static_cast<int>(std::ceil(cells * error / target * 1.05));
  while ((error = error_vs_truth(run_upwind(cells))) > target) cells = cells * 11 / 10;
  std::fprintf(stderr, "upwind: %d cells reach max rel error %.3e in y (target %.0e)\n", cells,
               error, target);
  return cells;
}

ClosedLoopResult run_on(const FactoredPlant& plant) {
  Setup& s = setup();
  return simulate_closed_loop(plant, s.reference, s.controller, s.bounds, s.options);
}

void BM_Characteristics(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(run_characteristics().y.back());
  state.counters["rel_error_y"] = error_vs_truth(run_characteristics());
}
void BM_CharacteristicsReusedPlant(benchmark::State& state) {
  Setup& s = setup();
  const CharacteristicsPlant plant(s.eq, s.x0, s.options.horizon);
  for (auto _ : state) benchmark::DoNotOptimize(run_on(plant).y.back());
  ClosedLoopResult run = run_on(plant);
  state.counters["rel_error_y"] = error_vs_truth(run);
  state.counters["steps"] = static_cast<double>(run.steps);
  state.counters["rejected"] = static_cast<double>(run.rejected_steps);
}
void BM_CharacteristicsPlant(benchmark::State& state) {
  Setup& s = setup();
  for (auto _ : state) {
    const CharacteristicsPlant plant(s.eq, s.x0, s.options.horizon);
    benchmark::DoNotOptimize(plant.free_output(1.0));
  }
}
void BM_Galerkin2Pairs(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(run_galerkin().y.back());
  state.counters["rel_error_y"] = error_vs_truth(run_galerkin());
}
void BM_UpwindAt1em4(benchmark::State& state) {
  int cells = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(run_upwind(cells).y.back());
  state.counters["cells"] = cells;
  state.counters["rel_error_y"] = error_vs_truth(run_upwind(cells));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::fprintf(stderr, "characteristics: max rel error in y %.3e vs a finer exact run\n",
               error_vs_truth(run_characteristics()));
  std::fprintf(stderr, "galerkin (2 pairs): max rel error in y %.3e vs the exact plant\n",
               error_vs_truth(run_galerkin()));
  int cells = upwind_cells_for(1e-4);
  benchmark::RegisterBenchmark("closed_loop/characteristics", BM_Characteristics)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop/characteristics_reused_plant",
                               BM_CharacteristicsReusedPlant)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("plant/characteristics", BM_CharacteristicsPlant)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop/galerkin_2_pairs", BM_Galerkin2Pairs)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop/upwind_1e-4", BM_UpwindAt1em4)
      ->Arg(cells)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(2);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
