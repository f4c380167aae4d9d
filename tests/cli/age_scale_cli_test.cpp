// analyze-model, verify-tracking (every plant) and plan-reference with
// default options when ages are in other units: the paper's model rescaled in
// age by c (A = 2c, mu = 0.1/c, k(a) = k0 (a/c)(2 - a/c)/c, p = 1/c, D in [0.5, 1.5]/c,
// times c for the reference, the gains and the horizon). The scaling law is
// the independent check: D* = 1/c, spectrum s/c, and the tracked output at
// time c t equals the paper's at time t; a plan's margin scales by 1/c.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "scratch_run.h"

namespace age_scale_cli_test {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path dir() {
  static const fs::path d = yieldtrack::testing::scratch_folder("age_scale");
  return d;
}

int run(const std::string& arguments) {
  return yieldtrack::testing::run_cli(dir(), arguments).code;
}

json read(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

std::string name(double c) {
  std::string s = std::to_string(c);
  for (char& ch : s) ch = ch == '.' ? '_' : ch;
  return s;
}

fs::path write(const std::string& file, const json& value) {
  const fs::path path = dir() / file;
  std::ofstream(path) << value.dump(1);
  return path;
}

fs::path model(double c) {
  return write("model_" + name(c) + ".json",
               {{"age_max", 2 * c},
                {"mortality", "mu"},
                {"birth_kernel", "k0 * (a/c) * (2 - a/c) / c"},
                {"output_weight", "1 / c"},  // y = <p, x> is then the paper's y
                {"constants", {{"mu", 0.1 / c}, {"k0", 2.0}, {"c", c}}},
                {"dilution_bounds", {0.5 / c, 1.5 / c}},
                {"calibrate", {{"constant", "k0"}, {"equilibrium_dilution", 1.0 / c}}}});
}

fs::path scenario(double c, const std::string& plant) {
  return write("scenario_" + name(c) + "_" + plant + ".json",
               {{"model", model(c).string()},
                {"initial_profile", {{"formula", "exp(-1.3 * a / c)"}, {"make_compatible", true}}},
                {"reference",
                 {{"type", "polynomial_transition"}, {"from", 1}, {"to", 3}, {"duration", 5 * c}}},
                {"controller",
                 {{"gamma", 2 / c},
                  {"observer_gains", {4 / c, 8 / (c * c)}},
                  {"observer_initial", {0, 0.5 / c}}}},
                {"simulation", {{"plant", plant}, {"horizon", 20 * c}}}});
}

class AgeScale : public ::testing::TestWithParam<double> {};

TEST_P(AgeScale, AnalyzeModelFindsTheScaledSpectrum) {
  const double c = GetParam();
  const fs::path out = dir() / ("analysis_" + name(c) + ".json");
  ASSERT_EQ(run("analyze-model " + model(c).string() + " --output " + out.string()), 0);
  const json r = read(out);
  EXPECT_NEAR(r["equilibrium_dilution"].get<double>() * c, 1.0, 1e-10);
  EXPECT_TRUE(r["spectrum_complete"].get<bool>());
  ASSERT_GE(r["spectrum"].size(), 5u);
  // The paper's printed roots (docs/equations.md): -2.0169 +- 4.4134j, -2.4935 +- 7.6160j.
  EXPECT_NEAR(r["spectrum"][1][0].get<double>() * c, -2.0169, 1e-4);
  EXPECT_NEAR(r["spectrum"][1][1].get<double>() * c, 4.4134, 1e-4);
  EXPECT_NEAR(r["spectrum"][3][0].get<double>() * c, -2.4935, 1e-4);
  EXPECT_NEAR(r["spectrum"][3][1].get<double>() * c, 7.6160, 1e-4);
}

// y at time c t against the paper's run at t, for every plant.
TEST_P(AgeScale, VerifyTrackingMatchesThePaperRunAtScaledTimes) {
  const double c = GetParam();
  for (const std::string plant : {"characteristics", "galerkin", "upwind"}) {
    const fs::path paper = dir() / ("paper_" + plant + ".json");
    const fs::path scaled = dir() / ("scaled_" + name(c) + "_" + plant + ".json");
    ASSERT_EQ(
        run("verify-tracking " + scenario(1.0, plant).string() + " --output " + paper.string()), 0)
        << plant;
    ASSERT_EQ(
        run("verify-tracking " + scenario(c, plant).string() + " --output " + scaled.string()), 0)
        << plant;
    const json a = read(paper)["series"], b = read(scaled)["series"];
    ASSERT_EQ(a["t"].size(), b["t"].size()) << plant;  // default output step horizon / 2000
    double worst = 0;
    for (std::size_t i = 0; i < a["t"].size(); ++i) {
      EXPECT_NEAR(b["t"][i].get<double>(), c * a["t"][i].get<double>(), 1e-9 * c);
      worst = std::max(worst, std::abs(b["y"][i].get<double>() / a["y"][i].get<double>() - 1));
    }
    EXPECT_LT(worst, 1e-6) << plant << ", c = " << c;
    EXPECT_LT(std::abs(b["log_error"].back().get<double>()), 1e-3) << plant;
  }
}

TEST_P(AgeScale, PlanReferenceMarginScalesWithTheAgeUnit) {
  const double c = GetParam();
  auto plan = [&](double scale) {
    const fs::path request =
        write("plan_" + name(scale) + ".json", {{"model", model(scale).string()},
                                                {"kind", "transition"},
                                                {"horizon", 5 * scale},
                                                {"from", 1.0},
                                                {"to", 3.0},
                                                {"knots", 16},
                                                {"objective", {{"type", "margin"}}}});
    const fs::path out = dir() / ("planned_" + name(scale) + ".json");
    EXPECT_EQ(run("plan-reference " + request.string() + " --output " + out.string()), 0);
    return read(out)["report"]["margin"].get<double>();
  };
  const double paper = plan(1.0), scaled = plan(c);
  EXPECT_GT(paper, 0);
  EXPECT_NEAR(scaled * c / paper, 1.0, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Units, AgeScale, ::testing::Values(0.005, 50.0, 500.0));

}  // namespace age_scale_cli_test
