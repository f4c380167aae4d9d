// yieldtrack fit: a 3-constant fit (k0, m1, c) to the 50 samples of
// examples/fit/run1.csv, as a process and in parts, with its cost as a
// multiple of a verify-tracking process measured in the same run (target: at
// most 150). Where the time goes:
//   fit/part/*               its parts: the model rebuilt, D*, the profile and the plant
//   fit/plant_evaluation     one parameter value: the model rebuilt, D*, the exact plant
//   fit/sensitivities_*      one Jacobian (central: 2 p + 1 plants, Richardson: 4 p + 1)
//   fit/one_search           one search from the initial values, no profiles
//   fit/default              what the command computes: 4 starts, covariance, profiles
//   process/fit, process/verify-tracking   whole processes (CPU time of the child)
// The counter plant_equivalents is a part's time in plant evaluations.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/child_process.h"
#include <yieldtrack/identify/fit.h>
#include <yieldtrack/identify/free_output_model.h>
#include <yieldtrack/identify/sensitivity.h>
#include <yieldtrack/io/fit_json.h>

namespace {

namespace fs = std::filesystem;
using namespace yieldtrack;

const fs::path kSource = YIELDTRACK_SOURCE_DIR;

using bench::child_cpu_ms;

fs::path scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("yieldtrack-bench-fit-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::vector<std::string> verify_tracking() {
  return {YIELDTRACK_CLI, "verify-tracking", (kSource / "examples/paper/transition.json").string(),
          "--output", (scratch() / "vt.json").string()};
}

std::vector<std::string> fit_command() {
  return {YIELDTRACK_CLI, "fit", (kSource / "examples/fit/fit.json").string(), "--output",
          (scratch() / "fit.json").string()};
}

// The median of `n` runs of verify-tracking, the unit of the ratio.
double verify_tracking_ms() {
  static const double ms = [] {
    std::vector<double> t;
    for (int i = 0; i < 9; ++i) t.push_back(child_cpu_ms(verify_tracking()));
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
  }();
  return ms;
}

const FitSpec& spec() {
  static const FitSpec s = io::load_fit_file(kSource / "examples/fit/fit.json").spec;
  return s;
}

// The model at the example's samples, and the initial values.
struct Setup {
  FreeOutputModel model;
  Eigen::VectorXd theta;
};
const Setup& setup() {
  static const Setup s = [] {
    const ReactorLog& log = spec().experiments[0].log;
    std::vector<double> tau;
    for (std::size_t i : log.measured()) tau.push_back(log.t[i] - log.t.front());
    Eigen::VectorXd theta(3);
    for (int j = 0; j < 3; ++j) theta[j] = spec().estimate[j].initial;
    return Setup{FreeOutputModel(spec(), {tau}, {log.t.back() - log.t.front()}), theta};
  }();
  return s;
}

double plant_ms() {
  static const double ms = [] {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 20; ++i) benchmark::DoNotOptimize(setup().model.evaluate(setup().theta));
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
               .count() /
           20;
  }();
  return ms;
}

void report_plants(benchmark::State& state, double total_ms) {
  state.counters["plant_equivalents"] =
      benchmark::Counter(total_ms / plant_ms(), benchmark::Counter::kAvgIterations);
}

void BM_PlantEvaluation(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(setup().model.evaluate(setup().theta));
}

// The parts of one plant evaluation: the model rebuilt from its spec (the
// formulas parsed, their finiteness proven), D* and the equilibrium's tables,
// and the exact plant on [0, 10] with h at the 50 sample times.
void BM_ModelBuild(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(build_model(spec().model));
}

void BM_Equilibrium(benchmark::State& state) {
  const AgeModel model = build_model(spec().model);
  for (auto _ : state) benchmark::DoNotOptimize(Equilibrium::compute(model));
}

void BM_Plant(benchmark::State& state) {
  const auto eq = setup().model.equilibrium(setup().theta);
  for (auto _ : state) benchmark::DoNotOptimize(setup().model.log_output(*eq, setup().theta, 0));
}

void BM_Sensitivities(benchmark::State& state, DifferenceScheme scheme) {
  double ms = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(log_output_sensitivities(setup().model, setup().theta, scheme));
    ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  report_plants(state, ms);
}

void BM_Fit(benchmark::State& state, bool full) {
  FitSpec s = spec();
  if (!full) {
    s.options.starts = 1;
    s.options.profiles = false;
  }
  double ms = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(fit(s));
    ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  report_plants(state, ms);
}

void BM_Process(benchmark::State& state, bool is_fit) {
  double ms = 0;
  for (auto _ : state) ms += child_cpu_ms(is_fit ? fit_command() : verify_tracking());
  state.counters["cpu_ms"] = benchmark::Counter(ms, benchmark::Counter::kAvgIterations);
  if (is_fit)
    state.counters["ratio_to_verify_tracking"] =
        benchmark::Counter(ms / verify_tracking_ms(), benchmark::Counter::kAvgIterations);
}

}  // namespace

BENCHMARK(BM_ModelBuild)->Name("fit/part/model_build")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Equilibrium)->Name("fit/part/equilibrium")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Plant)->Name("fit/part/plant_and_profile")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlantEvaluation)->Name("fit/plant_evaluation")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Sensitivities, central, DifferenceScheme::kCentral)
    ->Name("fit/sensitivities_central")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Sensitivities, richardson, DifferenceScheme::kRichardson)
    ->Name("fit/sensitivities_richardson")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fit, one_search, false)->Name("fit/one_search")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Fit, default, true)->Name("fit/default")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Process, verify_tracking, false)
    ->Name("process/verify-tracking")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Process, fit, true)->Name("process/fit")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
