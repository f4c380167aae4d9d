// What verify-tracking and certify say about what Theorem 1 covers: a
// reference with no verified tail is checked on a window only (not VALID),
// a sampled-data run is not covered, and a VALID certificate contradicted by
// a run that does not converge is flagged. The facts the checks rest on are
// closed forms: y = exp(0.001 t^2) has v' = 0.002 t, which leaves the class
// (-0.5, 0.5) only at t = 250; a zero-order hold of period 1 on the paper's
// loop (gains 2, 4, 8) leaves a limit cycle of amplitude about 0.5 in ln y.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "scratch_run.h"

namespace certificate_coverage_cli_test {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path dir() {
  static const fs::path d = yieldtrack::testing::scratch_folder("coverage");
  return d;
}

yieldtrack::testing::CliResult run(const std::string& arguments) {
  return yieldtrack::testing::run_cli(dir(), arguments);
}

json read(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

fs::path paper_scenario(const std::string& file, const json& changes) {
  const std::string examples = std::string(YIELDTRACK_SOURCE_DIR) + "/examples/paper/";
  json s = read(examples + "transition.json");
  s["model"] = examples + "model.json";
  s.merge_patch(changes);
  const fs::path path = dir() / file;
  std::ofstream(path) << s.dump(1);
  return path;
}

TEST(CertificateCoverage, UnboundedFormulaIsNotCertified) {
  const fs::path scenario = paper_scenario("unbounded.json", {{"reference",
                                                               {{"type", "formula"},
                                                                {"y", "exp(0.001*t^2)"},
                                                                {"from", nullptr},
                                                                {"to", nullptr},
                                                                {"duration", nullptr}}},
                                                              {"simulation", {{"horizon", 10}}}});
  const fs::path out = dir() / "unbounded_result.json";
  const auto r = run("verify-tracking " + scenario.string() + " --output " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const json result = read(out);
  EXPECT_FALSE(result["validity"]["proven"].get<bool>());
  EXPECT_FALSE(result["validity"]["in_class"].get<bool>());
  EXPECT_EQ(result["validity"]["checked_window"], json::parse("[0, 100]"));
  EXPECT_FALSE(result["certificate"]["valid"].get<bool>());
  EXPECT_FALSE(result["certificate"]["validity"]["proven"].get<bool>());
  EXPECT_NE(r.out.find("certificate NOT VALID"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("validity not proven"), std::string::npos) << r.out;

  const fs::path cert = dir() / "unbounded_certificate.json";
  ASSERT_EQ(run("certify " + scenario.string() + " --output " + cert.string()).code, 0);
  const json c = read(cert);
  EXPECT_FALSE(c["certificate"]["valid"].get<bool>());
  EXPECT_EQ(c["validity"]["checked_window"], json::parse("[0, 100]"));
  EXPECT_NE(c["certificate"]["reasons"][0].get<std::string>().find("B2 not proven"),
            std::string::npos);
}

TEST(CertificateCoverage, WrongFormulaDerivativeIsExit2NamingTheField) {
  const fs::path scenario =
      paper_scenario("wrong_derivative.json", {{"reference",
                                                {{"type", "formula"},
                                                 {"y", "2 + 0.1*sin(t)"},
                                                 {"derivative", "0"},
                                                 {"tail", "periodic"},
                                                 {"tail_time", 6.283185307179586},
                                                 {"from", nullptr},
                                                 {"to", nullptr},
                                                 {"duration", nullptr}}}});
  const fs::path out = dir() / "wrong_derivative_result.json";
  const auto r = run("verify-tracking " + scenario.string() + " --output " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("reference.derivative"), std::string::npos) << r.out;
  // y' = 0.1 cos t: the reported rate is within 0.1 of 0, never 0 at the worst point.
  EXPECT_NE(r.out.find("it gives 0 but y changes at the rate"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CertificateCoverage, SampledDataIsNotCoveredAndANonConvergingRunIsFlagged) {
  const fs::path fine = paper_scenario(
      "sampled_fine.json",
      {{"controller", {{"sample_period", 0.05}}}, {"simulation", {{"horizon", 40}}}});
  const auto ok =
      run("verify-tracking " + fine.string() + " --output " + (dir() / "fine.json").string());
  ASSERT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(ok.out.find("certificate (feedback law on this reference; this run is sampled data "
                        "(T = 0.05), not covered) VALID"),
            std::string::npos)
      << ok.out;
  EXPECT_EQ(ok.out.find("DOES NOT CONVERGE"), std::string::npos) << ok.out;

  const fs::path coarse =
      paper_scenario("sampled_coarse.json",
                     {{"controller", {{"sample_period", 1.0}}}, {"simulation", {{"horizon", 40}}}});
  const fs::path out = dir() / "coarse.json";
  const auto bad = run("verify-tracking " + coarse.string() + " --output " + out.string());
  ASSERT_EQ(bad.code, 0) << bad.out;
  EXPECT_NE(bad.out.find("WARNING: THE RUN DOES NOT CONVERGE"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("sample period 1"), std::string::npos) << bad.out;
  const json warnings = read(out)["warnings"];
  EXPECT_NE(warnings.dump().find("DOES NOT CONVERGE"), std::string::npos);
}

TEST(CertificateCoverage, DegreeOneReferenceFileIsRejected) {
  const fs::path file = dir() / "degree1.json";
  std::ofstream(file) << R"({"type": "bspline_log", "degree": 1,
    "knots": [0, 0, 1, 2, 3, 4, 4], "coefficients": [0, 0.1, 0.2, 0.2, 0.2],
    "domain": [0, 4], "periodic": false})";
  const fs::path scenario = paper_scenario("degree1_scenario.json", {{"reference",
                                                                      {{"type", "file"},
                                                                       {"path", file.string()},
                                                                       {"from", nullptr},
                                                                       {"to", nullptr},
                                                                       {"duration", nullptr}}}});
  const auto r = run("verify-tracking " + scenario.string() + " --output " +
                     (dir() / "degree1_result.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("degree"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("C1"), std::string::npos) << r.out;
}

}  // namespace certificate_coverage_cli_test
