// Sweep throughput (closed loops per second, wall time): a 1000-case gain
// sweep whose cases share one exact plant, and a 100-case model sweep (each
// case its own plant), each on 1 and 2 threads in one process; and the gain
// sweep run by the program, on 1 process of 2 threads against 2 MPI ranks of
// one thread (mpirun, when built with MPI). The cases are the paper's start-up
// transition on the exact plant, horizon 20, output step 0.01
// (examples/paper/transition.json). CPU times: an in-process sweep's is the
// whole process's, every thread's (MeasureProcessCPUTime: the cost of the
// cases, which a loaded machine disturbs less than the wall time); the
// program's is its processes' (the counter cpu_ms, user + system per run).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <yieldtrack/io/json_util.h>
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

// The CPU time (user + system) of the finished child processes so far, in ms.
double children_cpu_ms() {
  struct rusage usage {};
  ::getrusage(RUSAGE_CHILDREN, &usage);
  auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec * 1e-3; };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

const char* const kGainGrid = R"([
    {"path": "controller.gamma", "range": [1, 4], "count": 40},
    {"path": "controller.observer_gains[0]", "range": [2, 8], "count": 25}])";

// 1000 cases: gamma x l1 on one shared plant.
void BM_GainSweepSharedPlant(benchmark::State& state) {
  static const auto sweep = spec(kGainGrid, "grid", 0);
  run(state, sweep);
}
BENCHMARK(BM_GainSweepSharedPlant)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// 100 cases: the mortality varies, so every case builds its own plant.
void BM_ModelSweep(benchmark::State& state) {
  static const auto sweep =
      spec(R"([{"path": "model.constants.mu", "uniform": [0.05, 0.15]}])", "monte_carlo", 100);
  run(state, sweep);
}
BENCHMARK(BM_ModelSweep)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The gain sweep through the program: arg 0 = one process of 2 threads,
// arg 1 = mpirun -np 2 --threads 1 (process start, MPI start-up and the
// journal included in both).
void BM_GainSweepProgram(benchmark::State& state) {
  const bool mpi = state.range(0) == 1;
  if (mpi && !YIELDTRACK_HAVE_MPI) return state.SkipWithError("built without MPI");
  const fs::path dir =
      fs::temp_directory_path() / ("yieldtrack_bench_sweep_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Json json = Json::parse(std::string(R"({"vary": )") + kGainGrid + "}");
  json["base"] = (kPaper / "transition.json").string();
  std::ofstream(dir / "gains.json") << json.dump();
  const std::string command =
      (mpi ? std::string(YIELDTRACK_MPIEXEC) + " --allow-run-as-root --oversubscribe -np 2 "
           : std::string()) +
      YIELDTRACK_CLI + " sweep " + (dir / "gains.json").string() + " --out-dir " +
      (dir / "out").string() + " --quiet --no-figures --threads " + (mpi ? "1" : "2") +
      " > /dev/null";
  long cases = 0;
  const double cpu_before = children_cpu_ms();
  for (auto _ : state) {
    fs::remove_all(dir / "out");
    if (std::system(command.c_str()) != 0) return state.SkipWithError("the sweep failed");
    cases += 1000;
  }
  fs::remove_all(dir);
  state.counters["closed_loops_per_s"] =
      benchmark::Counter(static_cast<double>(cases), benchmark::Counter::kIsRate);
  state.counters["cpu_ms"] =
      benchmark::Counter(children_cpu_ms() - cpu_before, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_GainSweepProgram)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
