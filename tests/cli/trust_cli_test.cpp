// What every command promises about its inputs and outputs, run through the
// built program: the standing assumptions are checked by every command (a
// broken one is refused, never certified), limits are reported as limits
// (exit 1 naming the limit, not an internal error), outputs are never left
// half-written (SIGTERM, stale temporaries) and the output size is estimated
// within a factor 2 of the files written.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "tests/cli/scratch_run.h"
#include <yieldtrack/io/resource_estimate.h>
#include <yieldtrack/io/scenario_json.h>

namespace trust_cli_test {

namespace fs = std::filesystem;
using nlohmann::json;
using yieldtrack::testing::run_cli;

const fs::path kExamples = fs::path(YIELDTRACK_SOURCE_DIR) / "examples";

// A scratch folder with a copy of examples/.
fs::path fresh(const std::string& name) {
  const fs::path dir = yieldtrack::testing::scratch_folder("trust_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(kExamples, dir / "examples", fs::copy_options::recursive);
  return dir;
}

json read(const fs::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

void write(const fs::path& file, const json& value) { std::ofstream(file) << value.dump(1); }

// The paper's transition with the model's dilution bounds replaced.
fs::path transition_with_bounds(const fs::path& dir, double low, double high) {
  json model = read(dir / "examples/paper/model.json");
  model["dilution_bounds"] = {low, high};
  write(dir / "examples/paper/model.json", model);
  return dir / "examples/paper/transition.json";
}

TEST(TrustCli, ANegativeDilutionMinIsRefusedByEveryCommand) {
  const fs::path dir = fresh("a2");
  const fs::path scenario = transition_with_bounds(dir, -0.5, 1.5);
  const fs::path model = dir / "examples/paper/model.json";
  const std::string commands[] = {
      "analyze-model " + model.string(),
      "verify-tracking " + scenario.string() + " --output " + (dir / "r.json").string(),
      "certify " + scenario.string(), "tune " + scenario.string(),
      "plan-reference " + (dir / "examples/planner/startup_margin.json").string() + " --output " +
          (dir / "ref.json").string()};
  for (const std::string& command : commands) {
    const auto r = run_cli(dir, command);
    EXPECT_EQ(r.code, 2) << command << "\n" << r.out;
    EXPECT_NE(r.out.find("A2 fails"), std::string::npos) << command << "\n" << r.out;
    EXPECT_EQ(r.out.find("VALID"), std::string::npos) << command << "\n" << r.out;
  }
}

TEST(TrustCli, CertifyRefusesTheInitialProfilesVerifyTrackingRefuses) {
  const fs::path dir = fresh("a3");
  for (const char* profile : {"-0.054*a + exp(-1.30*a)", "exp(-a)"}) {
    json s = read(dir / "examples/paper/transition.json");
    s["initial_profile"] = profile;
    const fs::path file = dir / "examples/paper/profile.json";
    write(file, s);
    const auto verify =
        run_cli(dir, "verify-tracking " + file.string() + " --output " + (dir / "r.json").string());
    const auto certify = run_cli(dir, "certify " + file.string());
    EXPECT_EQ(verify.code, 2) << profile << "\n" << verify.out;
    EXPECT_EQ(certify.code, 2) << profile << "\n" << certify.out;
    EXPECT_NE(certify.out.find("A3 fails"), std::string::npos) << certify.out;
    EXPECT_EQ(certify.out.find("VALID"), std::string::npos) << certify.out;
  }
}

TEST(TrustCli, PlanAtItsIterationLimitSaysWhichLimitAndWhatToChange) {
  const fs::path dir = fresh("iterations");
  const auto r =
      run_cli(dir, "plan-reference " + (dir / "examples/planner/startup_margin.json").string() +
                       " --output " + (dir / "ref.json").string() + " --max-iterations 2");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("max_iterations = 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--max-iterations"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "ref.json"));
}

TEST(TrustCli, AnalyzeModelPrintsTheInitialOutput) {
  const fs::path dir = fresh("y0");
  // x0 = 2 exp(-a): <p, x0> = 2 (1 - e^{-2}) with p = 1 on [0, 2].
  const auto r = run_cli(dir, "analyze-model " + (dir / "examples/paper/model.json").string() +
                                  " --initial-profile \"2*exp(-a)\" --make-compatible");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("y(0) = <p, x0> = 1.72933"), std::string::npos) << r.out;
}

TEST(TrustCli, StaleTemporariesOfAnOutputAreRemovedLiveOnesKept) {
  const fs::path dir = fresh("stale");
  const fs::path out = dir / "r.json";
  const fs::path dead = dir / "r.json.tmp4194305";  // above the largest pid_max: no process
  const fs::path live = dir / ("r.json.tmp" + std::to_string(::getpid()));
  const fs::path other = dir / "other.json.tmp4194305";  // not this output's temporary
  for (const fs::path& f : {dead, live, other}) std::ofstream(f) << "half";
  const auto r =
      run_cli(dir, "verify-tracking " + (dir / "examples/paper/transition.json").string() +
                       " --output " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
}

// SIGTERM while the result is being written: no temporary is left and the
// process ends by the signal.
TEST(TrustCli, SigtermDuringAWriteLeavesNoTemporary) {
  const fs::path dir = fresh("sigterm");
  json s = read(dir / "examples/paper/transition.json");
  s["simulation"]["horizon"] = 400;
  s["simulation"]["output_step"] = 0.0005;  // 8e5 samples, a result of about 130 MB
  const fs::path file = dir / "examples/paper/long.json";
  write(file, s);
  const fs::path out = dir / "long_result.json";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cli = YIELDTRACK_CLI;
    ::execl(cli.c_str(), cli.c_str(), "verify-tracking", file.c_str(), "--output", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const fs::path temporary = dir / ("long_result.json.tmp" + std::to_string(pid));
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(temporary) &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(240))
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  ASSERT_TRUE(fs::exists(temporary)) << "the write never started";
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_FALSE(fs::exists(out));
}

// The estimate of what verify-tracking writes against the files it wrote.
TEST(TrustCli, OutputEstimateIsWithinAFactorTwoOfTheFilesWritten) {
  const fs::path dir = fresh("estimate");
  for (const char* plant : {"characteristics", "galerkin"}) {
    const fs::path scenario = dir / "examples/paper/transition.json";
    const std::string prefix = (dir / plant).string();
    const auto r =
        run_cli(dir, "verify-tracking " + scenario.string() + " --plant " + plant + " --output " +
                         prefix + ".json --csv " + prefix + ".csv --plots " + prefix + "_plots");
    ASSERT_EQ(r.code, 0) << r.out;
    double written = fs::file_size(prefix + ".json") + fs::file_size(prefix + ".csv");
    int figures = 0;
    for (const auto& f : fs::directory_iterator(prefix + "_plots")) {
      written += static_cast<double>(fs::file_size(f.path()));
      ++figures;
    }
    yieldtrack::Scenario s = yieldtrack::io::load_scenario_file(scenario);
    s.plant.plant = plant;
    const double estimate =
        yieldtrack::io::estimate_verification_outputs(s, true, figures).output_bytes;
    EXPECT_GE(estimate, written) << plant;
    EXPECT_LE(estimate, 2 * written + 5e5 * figures) << plant;  // figures: a fixed 0.5 MB each
  }
}

TEST(TrustCli, ARunWritingMoreThanTheOutputLimitIsRefusedFirst) {
  const fs::path dir = fresh("output_limit");
  json s = read(dir / "examples/paper/transition.json");
  s["simulation"]["horizon"] = 6e4;  // 6e6 samples: 1.2 GB of JSON, 0.6 GB of memory
  const fs::path file = dir / "examples/paper/huge.json";
  write(file, s);
  const auto r =
      run_cli(dir, "verify-tracking " + file.string() + " --output " + (dir / "h.json").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("of output"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("simulation.horizon"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "h.json"));
}

}  // namespace trust_cli_test
