// Sweep throughput (closed loops per second, wall time): a gain sweep whose
// cases share one exact plant, and a model sweep (each case its own plant),
// each on 1 and 2 threads. The cases are the paper's start-up transition on
// the exact plant, horizon 20, output step 0.01 (examples/paper/transition.json).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include <yieldtrack/study/sweep.h>

namespace {

namespace fs = std::filesystem;
using yieldtrack::study::Json;

const fs::path kPaper = fs::path(YIELDTRACK_SOURCE_DIR) / "examples" / "paper";

// The transition scenario, with x0 projected onto A3 for whatever model a case has.
yieldtrack::study::SweepSpec spec(const std::string& vary, const std::string& design,
                                  long samples) {
  Json json = Json::parse(R"({"vary": )" + vary + "}");
  json["base"] = yieldtrack::io::read_json_file(kPaper / "transition.json");
  json["base"]["initial_profile"] = {{"formula", "exp(-1.3*a)"}, {"make_compatible", true}};
  json["design"] = design;
  if (design != "grid") json["samples"] = samples, json["seed"] = 1;
  return yieldtrack::study::parse_sweep_spec(json, kPaper);
}

void run(benchmark::State& state, const yieldtrack::study::SweepSpec& sweep) {
  const fs::path dir =
      fs::temp_directory_path() / ("yieldtrack_bench_sweep_" + std::to_string(::getpid()));
  long cases = 0;
  for (auto _ : state) {
    fs::remove_all(dir);
    yieldtrack::study::SweepOptions options;
    options.out_dir = dir;
    options.threads = static_cast<int>(state.range(0));
    options.figures = false;
    const auto summary = yieldtrack::study::run_sweep(sweep, options);
    if (summary.by_status.size() != 1 || !summary.by_status.contains("ok"))
      state.SkipWithError("a case failed: the figures would not be closed loops");
    cases += summary.cases;
  }
  fs::remove_all(dir);
  state.counters["closed_loops_per_s"] =
      benchmark::Counter(static_cast<double>(cases), benchmark::Counter::kIsRate);
}

// 100 cases: gamma x l1 on one shared plant.
void BM_GainSweepSharedPlant(benchmark::State& state) {
  static const auto sweep = spec(R"([
      {"path": "controller.gamma", "range": [1, 4], "count": 10},
      {"path": "controller.observer_gains[0]", "range": [2, 8], "count": 10}])",
                                 "grid", 0);
  run(state, sweep);
}
BENCHMARK(BM_GainSweepSharedPlant)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// 20 cases: the mortality varies, so every case builds its own plant.
void BM_ModelSweep(benchmark::State& state) {
  static const auto sweep =
      spec(R"([{"path": "model.constants.mu", "uniform": [0.05, 0.15]}])", "monte_carlo", 20);
  run(state, sweep);
}
BENCHMARK(BM_ModelSweep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
