// The whole model analysis on the paper's system: build + calibrate,
// equilibrium, spectrum, assumptions; and the analyze-model process.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include <yieldtrack/io/model_json.h>
#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/spectrum.h>

namespace {

const std::string kPaper = std::string(YIELDTRACK_SOURCE_DIR) + "/examples/paper/model.json";

void BM_BuildAndCalibrate(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(yieldtrack::io::load_model_file(kPaper));
}
BENCHMARK(BM_BuildAndCalibrate)->Unit(benchmark::kMillisecond);

void BM_Equilibrium(benchmark::State& state) {
  const yieldtrack::AgeModel model = yieldtrack::io::load_model_file(kPaper);
  for (auto _ : state) benchmark::DoNotOptimize(yieldtrack::Equilibrium::compute(model));
}
BENCHMARK(BM_Equilibrium)->Unit(benchmark::kMillisecond);

void BM_Spectrum(benchmark::State& state) {
  const auto e = yieldtrack::Equilibrium::compute(yieldtrack::io::load_model_file(kPaper));
  for (auto _ : state) benchmark::DoNotOptimize(yieldtrack::compute_spectrum(e));
}
BENCHMARK(BM_Spectrum)->Unit(benchmark::kMillisecond);

void BM_B3(benchmark::State& state) {
  const auto e = yieldtrack::Equilibrium::compute(yieldtrack::io::load_model_file(kPaper));
  for (auto _ : state) benchmark::DoNotOptimize(yieldtrack::check_b3(e));
}
BENCHMARK(BM_B3)->Unit(benchmark::kMillisecond);

void BM_WholeAnalysis(benchmark::State& state) {
  for (auto _ : state) {
    const yieldtrack::AgeModel model = yieldtrack::io::load_model_file(kPaper);
    const auto e = yieldtrack::Equilibrium::compute(model);
    benchmark::DoNotOptimize(yieldtrack::check_a1(model));
    benchmark::DoNotOptimize(yieldtrack::check_b1(model, e.dilution()));
    benchmark::DoNotOptimize(yieldtrack::compute_spectrum(e));
    benchmark::DoNotOptimize(yieldtrack::check_b3(e));
  }
}
BENCHMARK(BM_WholeAnalysis)->Unit(benchmark::kMillisecond);

// The process a user runs (start-up, parsing, analysis, writing the report).
void BM_AnalyzeModelProcess(benchmark::State& state) {
  const std::string command = std::string(YIELDTRACK_CLI) + " analyze-model " + kPaper +
                              " --initial-profile 'exp(-a)' --make-compatible"
                              " --output /tmp/yieldtrack_bench_model.json > /dev/null";
  for (auto _ : state)
    if (std::system(command.c_str()) != 0) state.SkipWithError("analyze-model failed");
}
BENCHMARK(BM_AnalyzeModelProcess)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
