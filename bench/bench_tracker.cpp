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
// case); plant/characteristics is the precompute alone. The _1e-8 variants run
// the exact plant at the resolution that reaches 1e-8 in y (found at start-up:
// the coarsest of 24, 26, 28, 32 steps per unit age, then the largest closed-loop
// tolerance of 1e-9 ... 1e-11, that meets it, checked against the finer run). At the end the
// program prints on stderr how many times faster than the upwind baseline each closed loop ran
// (medians of this run when repeated).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>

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
  // The grid and tolerance that reach 1e-8 in y (resolution_for()).
  CharacteristicsOptions grid_1em8;
  ClosedLoopOptions at_1em8 = options;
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

ClosedLoopResult run_characteristics(const CharacteristicsOptions& grid,
                                     const ClosedLoopOptions& options) {
  Setup& s = setup();
  CharacteristicsPlant plant(s.eq, s.x0, options.horizon, grid);
  return simulate_closed_loop(plant, s.reference, s.controller, s.bounds, options);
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

// The coarsest grid, then the largest closed-loop tolerance, of the lists whose run meets
// `target` (checked against the finer run); the defaults if none does.
void resolution_for(double target, CharacteristicsOptions& grid, ClosedLoopOptions& options) {
  for (double steps : {24.0, 26.0, 28.0, 32.0}) {
    grid.steps_per_unit_age = steps;
    for (double tolerance : {1e-9, 3e-10, 1e-10, 3e-11, 1e-11}) {
      options.tolerance = tolerance;
      double error = error_vs_truth(run_characteristics(grid, options));
      if (error <= target) {
        std::fprintf(stderr,
                     "characteristics: %.0f steps per unit age and tolerance %.0e reach max rel "
                     "error %.3e in y (target %.0e)\n",
                     steps, tolerance, error, target);
        return;
      }
    }
  }
  grid = {};
  options = setup().options;
}

ClosedLoopResult run_on(const FactoredPlant& plant, const ClosedLoopOptions& options) {
  Setup& s = setup();
  return simulate_closed_loop(plant, s.reference, s.controller, s.bounds, options);
}

void characteristics(benchmark::State& state, const CharacteristicsOptions& grid,
                     const ClosedLoopOptions& options) {
  for (auto _ : state) benchmark::DoNotOptimize(run_characteristics(grid, options).y.back());
  ClosedLoopResult run = run_characteristics(grid, options);
  state.counters["rel_error_y"] = error_vs_truth(run);
  state.counters["steps"] = static_cast<double>(run.steps);
  state.counters["steps_per_unit_age"] = resolved_steps_per_unit_age(grid, 2.0);
}
void characteristics_reused_plant(benchmark::State& state, const CharacteristicsOptions& grid,
                                  const ClosedLoopOptions& options) {
  Setup& s = setup();
  const CharacteristicsPlant plant(s.eq, s.x0, options.horizon, grid);
  for (auto _ : state) benchmark::DoNotOptimize(run_on(plant, options).y.back());
  ClosedLoopResult run = run_on(plant, options);
  state.counters["rel_error_y"] = error_vs_truth(run);
  state.counters["steps"] = static_cast<double>(run.steps);
  state.counters["rejected"] = static_cast<double>(run.rejected_steps);
}
void BM_Characteristics(benchmark::State& state) { characteristics(state, {}, setup().options); }
void BM_CharacteristicsReusedPlant(benchmark::State& state) {
  characteristics_reused_plant(state, {}, setup().options);
}
void BM_CharacteristicsAt1em8(benchmark::State& state) {
  characteristics(state, setup().grid_1em8, setup().at_1em8);
}
void BM_CharacteristicsAt1em8ReusedPlant(benchmark::State& state) {
  characteristics_reused_plant(state, setup().grid_1em8, setup().at_1em8);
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

// Passes every report on to the usual console or JSON reporter and keeps each
// benchmark's CPU time (the median when repetitions are aggregated; CPU time
// because the machine is shared); at the end prints the upwind baseline's time
// over each closed loop's.
class UpwindRatioReporter : public benchmark::BenchmarkReporter {
 public:
  explicit UpwindRatioReporter(bool json) {
    if (json) {
      inner_ = std::make_unique<benchmark::JSONReporter>();
    } else {
      inner_ = std::make_unique<benchmark::ConsoleReporter>(
          isatty(STDOUT_FILENO) ? benchmark::ConsoleReporter::OO_Color
                                : benchmark::ConsoleReporter::OO_None);
    }
  }
  bool ReportContext(const Context& context) override {
    inner_->SetOutputStream(&GetOutputStream());
    inner_->SetErrorStream(&GetErrorStream());
    return inner_->ReportContext(context);
  }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      bool aggregate = run.run_type == Run::RT_Aggregate;
      if (run.error_occurred || (aggregate && run.aggregate_name != "median")) continue;
      seconds_[run.run_name.str()] =
          run.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
    }
    inner_->ReportRuns(runs);
  }
  void Finalize() override {
    inner_->Finalize();
    auto upwind = seconds_.end();
    for (auto it = seconds_.begin(); it != seconds_.end(); ++it) {
      if (it->first.rfind("closed_loop/upwind", 0) == 0) upwind = it;
    }
    if (upwind == seconds_.end()) return;
    for (const auto& [name, seconds] : seconds_) {
      if (name.rfind("closed_loop/", 0) != 0 || name == upwind->first) continue;
      std::fprintf(stderr, "%s: %.3g x faster than %s (CPU time, this run)\n", name.c_str(),
                   upwind->second / seconds, upwind->first.c_str());
    }
  }

 private:
  std::unique_ptr<benchmark::BenchmarkReporter> inner_;
  std::map<std::string, double> seconds_;
};

bool json_requested(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--benchmark_format=json") == 0) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const bool json = json_requested(argc, argv);
  benchmark::Initialize(&argc, argv);
  std::fprintf(stderr, "characteristics: max rel error in y %.3e vs a finer exact run\n",
               error_vs_truth(run_characteristics({}, setup().options)));
  resolution_for(1e-8, setup().grid_1em8, setup().at_1em8);
  std::fprintf(stderr, "galerkin (2 pairs): max rel error in y %.3e vs the exact plant\n",
               error_vs_truth(run_galerkin()));
  int cells = upwind_cells_for(1e-4);
  benchmark::RegisterBenchmark("closed_loop/characteristics", BM_Characteristics)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop/characteristics_reused_plant",
                               BM_CharacteristicsReusedPlant)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop/characteristics_1e-8", BM_CharacteristicsAt1em8)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop/characteristics_1e-8_reused_plant",
                               BM_CharacteristicsAt1em8ReusedPlant)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("plant/characteristics", BM_CharacteristicsPlant)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop/galerkin_2_pairs", BM_Galerkin2Pairs)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("closed_loop/upwind_1e-4", BM_UpwindAt1em4)
      ->Arg(cells)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(2);
  UpwindRatioReporter reporter(json);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
