// `yieldtrack plan-reference`: runs the built CLI on the examples and on bad
// or infeasible plans (exit codes, messages, nothing written on failure).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <yieldtrack/io/json_util.h>

namespace plan_reference_cli_test {

namespace fs = std::filesystem;
const fs::path kSource = YIELDTRACK_SOURCE_DIR;

struct CliRun {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CliRun run_cli(const std::string& arguments) {
  const fs::path dir = fs::temp_directory_path();
  const fs::path out = dir / "yieldtrack_plan_cli.out", err = dir / "yieldtrack_plan_cli.err";
  const std::string command =
      std::string(YIELDTRACK_CLI) + " " + arguments + " > " + out.string() + " 2> " + err.string();
  const int status = std::system(command.c_str());
  CliRun run;
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(out), run.err = slurp(err);
  return run;
}

fs::path write_plan(const std::string& name, const std::string& text) {
  const fs::path file = fs::temp_directory_path() / name;
  std::ofstream(file) << text;
  return file;
}

// Ipopt reads ipopt.opt from the working folder; an unknown option there makes
// its initialisation fail, and the failure reaches the command as an error
// (exit code 1, nothing written).
TEST(PlanReferenceCli, AnIpoptInitialisationFailureIsAnError) {
  const fs::path dir =
      fs::temp_directory_path() / ("yieldtrack_plan_cli_options_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "ipopt.opt") << "no_such_option 1\n";
  const fs::path output = dir / "ref.json";
  const std::string command = "cd " + dir.string() + " && " + YIELDTRACK_CLI + " plan-reference " +
                              (kSource / "examples/planner/startup_min_time.json").string() +
                              " --output " + output.string() + " > out.txt 2> err.txt";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = slurp(dir / "err.txt");
  EXPECT_NE(err.find("Ipopt could not be initialised"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(output));
  fs::remove_all(dir);
}

TEST(PlanReferenceCli, WritesExactlyTheReferenceFormat) {
  const fs::path output = fs::temp_directory_path() / "yieldtrack_cli_ref.json";
  fs::remove(output);
  const CliRun run =
      run_cli("plan-reference " + (kSource / "examples/planner/startup_margin.json").string() +
              " --output " + output.string() + " --samples 21");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("verdict:        usable"), std::string::npos) << run.out;
  const auto json = yieldtrack::io::read_json_file(output);
  std::set<std::string> keys;
  for (const auto& [key, value] : json.items()) keys.insert(key);
  EXPECT_EQ(keys, (std::set<std::string>{"type", "degree", "knots", "coefficients", "domain",
                                         "periodic", "after_domain", "samples", "report"}));
  std::set<std::string> report;
  for (const auto& [key, value] : json.at("report").items()) report.insert(key);
  EXPECT_EQ(report, (std::set<std::string>{"objective", "objective_steady_state", "margin",
                                           "sup_ratio", "inf_ratio", "ipopt"}));
  EXPECT_EQ(json.at("samples").at("t").size(), 21u);
  EXPECT_EQ(json.at("after_domain"), "hold");
  EXPECT_GE(json.at("report").at("margin").get<double>(), 0.225);
  fs::remove(output);
}

TEST(PlanReferenceCli, InfeasibleRequestNamesTheShortestDurationAndWritesNothing) {
  const fs::path plan = write_plan("yieldtrack_short_plan.json", R"({
    "model": ")" + (kSource / "examples/paper/model.json").string() + R"(",
    "kind": "transition", "horizon": 2, "from": 1, "to": 3, "knots": 12,
    "objective": "harvest", "margin": 0.05})");
  const fs::path output = fs::temp_directory_path() / "yieldtrack_never_written.json";
  fs::remove(output);
  const CliRun run = run_cli("plan-reference " + plan.string() + " --output " + output.string());
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("needs duration >= "), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(output));
  fs::remove(plan);
}

TEST(PlanReferenceCli, BadInputExitsTwoNamingTheField) {
  const fs::path plan = write_plan("yieldtrack_bad_plan.json", R"({
    "model": ")" + (kSource / "examples/paper/model.json").string() +
                                                                   R"(",
    "kind": "periodic", "horizon": 2, "knots": 20, "bounds": {"y_min": 1, "y_max": 3},
    "objective": {"type": "harvest", "weight": "1+0.8*sin(2*pi*t/2"}})");
  const CliRun run = run_cli("plan-reference " + plan.string() + " --output /tmp/unused.json");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("objective.weight"), std::string::npos) << run.err;
  fs::remove(plan);
}

TEST(PlanReferenceCli, HelpShowsAnExample) {
  const CliRun run = run_cli("plan-reference --help");
  EXPECT_EQ(run.code, 0);
  EXPECT_NE(run.out.find("Example"), std::string::npos);
  EXPECT_NE(run.out.find("--output"), std::string::npos);
}

}  // namespace plan_reference_cli_test
