// Whole commands as a user runs them: each iteration starts a fresh process
// (posix_spawn, output to /dev/null, files into a temporary folder) and waits
// for it. Run with --benchmark_repetitions=20 for the median of 20 cold runs
// (scripts/bench does). The floor is a program that does nothing, linked like
// yieldtrack; commands that neither plan nor plot must stay near it.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/child_process.h"

namespace {

namespace fs = std::filesystem;

const fs::path kSource = YIELDTRACK_SOURCE_DIR;

const fs::path& scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("yieldtrack-bench-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

double run(const std::vector<std::string>& command) {
  return yieldtrack::bench::child_cpu_ms(command);
}

void BM_Process(benchmark::State& state, std::vector<std::string> command) {
  run(command);  // check it works (and warm the page cache) before timing
  double cpu = 0;
  for (auto _ : state) cpu += run(command);
  state.counters["cpu_ms"] = benchmark::Counter(cpu, benchmark::Counter::kAvgIterations);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  // YIELDTRACK_BENCH_CLI: time another build of the program (a before/after comparison).
  const char* other = std::getenv("YIELDTRACK_BENCH_CLI");
  const std::string cli = other != nullptr ? other : YIELDTRACK_CLI, out = scratch().string();
  const std::string paper = (kSource / "examples/paper").string();
  struct Case {
    const char* name;
    std::vector<std::string> command;
  };
  const std::vector<Case> cases = {
      {"process/floor", {YIELDTRACK_PROCESS_FLOOR, "-"}},
      {"process/analyze-model", {cli, "analyze-model", paper + "/model.json"}},
      {"process/verify-tracking",
       {cli, "verify-tracking", paper + "/transition.json", "--output", out + "/result.json"}},
      {"process/plan-reference_min_time_16_knots",
       {cli, "plan-reference", (kSource / "examples/planner/startup_min_time.json").string(),
        "--output", out + "/reference.json"}},
  };
  for (const Case& c : cases) {
    benchmark::RegisterBenchmark(c.name, BM_Process, c.command)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fs::remove_all(scratch());
  return 0;
}
