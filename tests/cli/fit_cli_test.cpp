// `yieldtrack fit` and `yieldtrack design-experiment` on examples/fit: the
// estimates of run1.csv (written by make_log.py with its own solver from
// k0 = 2.2, m1 = 0.3, c = 1) lie within 3 standard errors of that truth, the
// fitted model plans a start-up with plan-reference, the figures are written;
// the design is a reactor log in fit's format with the sampling rows marked.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tests/cli/scratch_run.h"
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/io/reactor_log_csv.h>

namespace fit_cli_test {

namespace fs = std::filesystem;
using yieldtrack::io::Json;
using yieldtrack::testing::run_cli;

fs::path example_copy(const std::string& name) {
  const fs::path dir = yieldtrack::testing::scratch_folder(name);
  fs::remove_all(dir / "fit");
  fs::copy(fs::path(YIELDTRACK_SOURCE_DIR) / "examples" / "fit", dir / "fit",
           fs::copy_options::recursive);
  return dir;
}

TEST(FitCli, EstimatesTheExampleAndPlansWithTheFittedModel) {
  const fs::path dir = example_copy("fit_cli");
  const auto run = run_cli(dir, "fit " + (dir / "fit/fit.json").string() + " --output " +
                                    (dir / "result.json").string() + " --model-out " +
                                    (dir / "fit/fitted_model.json").string() + " --plots " +
                                    (dir / "figures").string());
  ASSERT_EQ(run.code, 0) << run.out;
  const Json result = yieldtrack::io::read_json_file(dir / "result.json");
  const std::map<std::string, double> truth{{"k0", 2.2}, {"m1", 0.3}, {"c", 1.0}};
  for (const auto& [name, value] : truth) {
    const Json& e = result["estimates"][name];
    EXPECT_LT(std::abs(e["value"].get<double>() - value), 3 * e["standard_error"].get<double>())
        << name;
    EXPECT_LT(e["profile_interval_95"][0].get<double>(), e["value"].get<double>());
    EXPECT_GT(e["profile_interval_95"][1].get<double>(), e["value"].get<double>());
  }
  EXPECT_EQ(result["samples"], 50);
  EXPECT_EQ(result["fitted_model"], yieldtrack::io::read_json_file(dir / "fit/fitted_model.json"));
  for (const char* figure : {"fit.svg", "residuals.svg", "profiles.svg"})
    EXPECT_TRUE(fs::exists(dir / "figures" / figure)) << figure;
  EXPECT_NE(run.out.find("fix their combination through D*"), std::string::npos) << run.out;

  std::ofstream(dir / "fit/plan.json")
      << R"({"model": "fitted_model.json", "kind": "transition", "from": 0.4, "to": 1.0,
             "knots": 16, "degree": 5, "objective": {"type": "min_time"}, "margin": 0.05})";
  const auto plan = run_cli(dir, "plan-reference " + (dir / "fit/plan.json").string() +
                                     " --output " + (dir / "startup.json").string());
  EXPECT_EQ(plan.code, 0) << plan.out;
  EXPECT_NE(plan.out.find("verdict:        usable"), std::string::npos) << plan.out;
  fs::remove_all(dir);
}

TEST(FitCli, DesignIsALogInFitsFormat) {
  const fs::path dir = example_copy("design_cli");
  const auto run =
      run_cli(dir, "design-experiment " + (dir / "fit/design.json").string() + " --output " +
                       (dir / "plan.csv").string() + " --json " + (dir / "design.json").string());
  ASSERT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find("predicted standard errors:  D-optimal  equally spaced"),
            std::string::npos)
      << run.out;
  std::ifstream in(dir / "plan.csv");
  std::stringstream text;
  text << in.rdbuf();
  const yieldtrack::ReactorLog plan =
      yieldtrack::io::parse_reactor_log_csv(text.str(), "plan.csv", "data");
  EXPECT_EQ(plan.t.front(), 0.0);
  EXPECT_TRUE(plan.measured().empty());  // nothing measured yet
  const Json design = yieldtrack::io::read_json_file(dir / "design.json");
  ASSERT_EQ(design["times"].size(), 12u);
  EXPECT_GT(design["log_det"].get<double>(), design["equal_log_det"].get<double>());
  for (const Json& t : design["times"]) {
    bool found = false;
    for (double x : plan.t) found = found || x == t.get<double>();
    EXPECT_TRUE(found) << t;
  }
  fs::remove_all(dir);
}

}  // namespace fit_cli_test
