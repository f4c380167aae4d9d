// verify-tracking as a user runs it: the paper's examples, exit codes for bad
// input, and that no result file is left behind on failure.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

namespace verify_tracking_cli_test {

namespace fs = std::filesystem;

int run_cli(const std::string& args) {
  std::string command = std::string(YIELDTRACK_CLI) + " verify-tracking " + args + " > " +
                        (fs::temp_directory_path() / "vt_stdout.txt").string() + " 2>&1";
  int status = std::system(command.c_str());
  return WEXITSTATUS(status);
}

std::string example(const std::string& name) {
  return std::string(YIELDTRACK_SOURCE_DIR) + "/examples/paper/" + name;
}

nlohmann::json read(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(VerifyTrackingCli, TransitionIsTrackedAndComparedWithGalerkin) {
  fs::path out = fs::temp_directory_path() / "vt_transition.json";
  fs::path csv = fs::temp_directory_path() / "vt_transition.csv";
  fs::path plots = fs::temp_directory_path() / "vt_transition_plots";
  fs::remove_all(plots);
  ASSERT_EQ(run_cli(example("transition.json") + " --output " + out.string() + " --csv " +
                    csv.string() + " --compare --plots " + plots.string()),
            0);
  nlohmann::json r = read(out);
  EXPECT_TRUE(r["validity"]["in_class"].get<bool>());
  EXPECT_EQ(r["series"]["t"].size(), 2001u);
  EXPECT_LT(std::abs(r["series"]["log_error"].back().get<double>()), 1e-3);
  // The smooth compatible profile (the paper's e^{-1.3a} with a compatibility
  // term): Galerkin with 2 pairs agrees with the exact plant within 1e-3.
  EXPECT_LT(r["compare"]["max_relative_difference_y"].get<double>(), 1e-3);
  EXPECT_TRUE(r["warnings"].is_array());
  EXPECT_TRUE(fs::exists(csv));
  EXPECT_TRUE(fs::exists(plots / "tracking.svg"));
  EXPECT_TRUE(fs::exists(plots / "reference.svg"));
}

TEST(VerifyTrackingCli, SharpProfileMakesGalerkinDifferenceVisible) {
  fs::path out = fs::temp_directory_path() / "vt_transition_bump.json";
  ASSERT_EQ(run_cli(example("transition_make_compatible.json") + " --output " + out.string() +
                    " --compare"),
            0);
  nlohmann::json r = read(out);
  // make_compatible adds a bump on [0, 0.5) outside the 2-pair trial span:
  // Galerkin is off by percents early on (README.md); the result says so.
  double difference = r["compare"]["max_relative_difference_y"].get<double>();
  EXPECT_GT(difference, 1e-3);
  EXPECT_LT(difference, 0.1);
  EXPECT_LT(r["compare"]["at_time"].get<double>(), 2.0);
  EXPECT_FALSE(r["warnings"].empty());
}

TEST(VerifyTrackingCli, RampRunsWithWarningAndSaturates) {
  fs::path out = fs::temp_directory_path() / "vt_ramp.json";
  ASSERT_EQ(run_cli(example("ramp.json") + " --output " + out.string() + " --compare"), 0);
  nlohmann::json r = read(out);
  // x0 = 0.3 x* lies in the trial span: Galerkin (2 pairs) matches the exact plant.
  EXPECT_LT(r["compare"]["max_relative_difference_y"].get<double>(), 1e-3);
  EXPECT_FALSE(r["validity"]["in_class"].get<bool>());
  EXPECT_NEAR(r["validity"]["t_crit"].get<double>(), 1.6, 1e-9);
  EXPECT_DOUBLE_EQ(r["series"]["dilution"][50].get<double>(), 0.5);  // D_min at t = 0.5
  EXPECT_FALSE(r["warnings"].empty());
}

TEST(VerifyTrackingCli, PrintedPeriodicIsReportedOutOfClass) {
  fs::path out = fs::temp_directory_path() / "vt_periodic.json";
  ASSERT_EQ(run_cli(example("periodic_printed.json") + " --output " + out.string() + " --compare"),
            0);
  nlohmann::json r = read(out);
  EXPECT_LT(r["compare"]["max_relative_difference_y"].get<double>(), 1e-3);
  EXPECT_FALSE(r["validity"]["in_class"].get<bool>());
  EXPECT_NEAR(r["validity"]["sup_ratio"].get<double>(), 2.57, 0.01);
  EXPECT_NEAR(r["validity"]["inf_ratio"].get<double>(), -1.83, 0.01);
  EXPECT_TRUE(r["validity"]["t_crit"].is_null());
}

TEST(VerifyTrackingCli, BadInputExitsWithTwoAndWritesNothing) {
  fs::path dir = fs::temp_directory_path() / "vt_bad";
  fs::create_directories(dir);
  fs::copy_file(example("model.json"), dir / "model.json", fs::copy_options::overwrite_existing);
  nlohmann::json s = read(example("transition.json"));
  auto expect_exit_2 = [&](nlohmann::json scenario, const std::string& label) {
    fs::path file = dir / "scenario.json", out = dir / "result.json";
    std::ofstream(file) << scenario.dump();
    fs::remove(out);
    EXPECT_EQ(run_cli(file.string() + " --output " + out.string()), 2) << label;
    EXPECT_FALSE(fs::exists(out)) << label;
  };
  nlohmann::json bad = s;
  bad["simulation"]["horizon"] = -1;
  expect_exit_2(bad, "negative horizon");
  bad = s;
  bad["simulation"]["output_step"] = 50;
  expect_exit_2(bad, "output step above horizon");
  bad = s;
  bad["simulation"]["plant"] = "magic";
  expect_exit_2(bad, "unknown plant");
  bad = s;
  bad["reference"]["type"] = "magic";
  expect_exit_2(bad, "unknown reference");
  bad = s;
  bad["controller"]["gamma"] = -1;
  expect_exit_2(bad, "negative gain");
  bad = s;
  bad["reference"] = {{"type", "constant"}, {"value", 0}};
  expect_exit_2(bad, "non-positive reference");
  bad = s;
  bad["reference"] = {{"type", "ramp"}, {"offset", 0.3}, {"slope", 0.75}};
  expect_exit_2(bad, "reference outside the class without allow_invalid_reference");
  bad = s;
  bad["initial_profile"] = "-0.054*a + exp(-1.30*a)";
  expect_exit_2(bad, "printed x0 fails A3");
}

// Only the commands that plan, plot, fit or journal a sweep load Ipopt, PLplot,
// Ceres or SQLite (their modules are opened at first use), and NLopt only where an
// optimiser runs (at the paper's gains the observer's (p1, p2) is proven in
// closed form): the dynamic loader lists every file it opens.
TEST(VerifyTrackingCli, LoadsNeitherIpoptNorPlplotNorSqliteNorNlopt) {
  const fs::path out = fs::temp_directory_path() / "vt_libraries.json";
  const fs::path trace = fs::temp_directory_path() / "vt_libraries.txt";
  const std::string command = "LD_DEBUG=files " + std::string(YIELDTRACK_CLI) +
                              " verify-tracking " + example("transition.json") + " --output " +
                              out.string() + " > " + trace.string() + " 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(command.c_str())), 0);
  std::ifstream in(trace);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("file=libmuparser.so"), std::string::npos) << "no loader trace";
  for (const char* library : {"libipopt", "libdmumps", "libplplot", "libsqlite3", "libnlopt",
                              "libglog", "libcholmod", "libyieldtrack_"})
    EXPECT_EQ(text.find(library), std::string::npos) << library << " loaded:\n" << text;
}

}  // namespace verify_tracking_cli_test
