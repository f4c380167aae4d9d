// Whole commands as a user runs them: each iteration starts a fresh process
// (posix_spawn, output to /dev/null, files into a temporary folder) and waits
// for it. Run with --benchmark_repetitions=20 for the median of 20 cold runs
// (scripts/bench does). The floor is a program that does nothing, linked like
// yieldtrack; commands that neither plan nor plot must stay near it.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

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

// Runs the command once; throws unless it exits with 0. Returns the child's
// CPU time (user + system) in ms, which a loaded machine disturbs less than
// the wall time.
double run(const std::vector<std::string>& command) {
  std::vector<char*> argv;
  for (const std::string& a : command) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  int status = 0;
  struct rusage usage {};
  int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0 || wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0)
    throw std::runtime_error("command failed: " + command[0] + " " + command[1]);
  auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec * 1e-3; };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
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
