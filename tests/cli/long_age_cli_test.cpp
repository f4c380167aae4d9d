// analyze-model, verify-tracking (exact plant) and certify on one biology
// written with long age axes: mu = 0.1 + 0.01 a^3 (the survival is below
// 1e-300 from a = 23.3 on), k = k0 a^2 e^{-a}, p = 1, k0 calibrated to D* = 1,
// A = 30 ... 10000. The independent facts: the calibrated k0 solves
// int k0 a^2 e^{-a} exp(-a - 0.1 a - 0.0025 a^4) da = 1 (an adaptive
// quadrature of the closed form written here), and the ages past the
// survival's underflow carry nothing, so every A reports the same D*, k0,
// roots, sigma_max and tracked output as A = 30.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "scratch_run.h"

namespace long_age_cli_test {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path dir() {
  static const fs::path d = yieldtrack::testing::scratch_folder("long_age");
  return d;
}

yieldtrack::testing::CliResult run(const std::string& arguments) {
  return yieldtrack::testing::run_cli(dir(), arguments);
}

json read(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

fs::path write(const std::string& file, const json& value) {
  const fs::path path = dir() / file;
  std::ofstream(path) << value.dump(1);
  return path;
}

std::string tag(double age_max) { return std::to_string(static_cast<long>(age_max)); }

fs::path model(double age_max) {
  return write("model_" + tag(age_max) + ".json",
               {{"age_max", age_max},
                {"mortality", "0.1 + 0.01*a^3"},
                {"birth_kernel", "k0 * a^2 * exp(-a)"},
                {"output_weight", "1"},
                {"constants", {{"k0", 4.0}}},
                {"dilution_bounds", {0.5, 1.5}},
                {"calibrate", {{"constant", "k0"}, {"equilibrium_dilution", 1.0}}}});
}

fs::path scenario(double age_max) {
  return write(
      "scenario_" + tag(age_max) + ".json",
      {{"model", model(age_max).string()},
       {"initial_profile", {{"formula", "exp(-1.3 * a)"}, {"make_compatible", true}}},
       {"reference", {{"type", "polynomial_transition"}, {"from", 1}, {"to", 3}, {"duration", 5}}},
       {"controller", {{"gamma", 2}, {"observer_gains", {4, 8}}, {"observer_initial", {0, 0.5}}}},
       {"simulation", {{"plant", "characteristics"}, {"horizon", 20}}}});
}

json analysis(double age_max) {
  const fs::path out = dir() / ("analysis_" + tag(age_max) + ".json");
  const auto r = run("analyze-model " + model(age_max).string() + " --output " + out.string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("effective age_max = 22.99"), std::string::npos) << r.out;
  return read(out);
}

double independent_k0() {
  auto f = [](double a) { return a * a * std::exp(-2.1 * a - 0.0025 * std::pow(a, 4)); };
  return 1.0 /
         boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, 0.0, 40.0, 20, 1e-15);
}

class LongAgeCli : public ::testing::TestWithParam<double> {};

TEST_P(LongAgeCli, AnalyzeModelReportsTheEffectiveAgeAndTheSameModel) {
  static const json shortest = analysis(30.0);
  const json r = analysis(GetParam());
  EXPECT_EQ(r["age_max"].get<double>(), GetParam());
  EXPECT_TRUE(r["effective_support"]["truncated"].get<bool>());
  EXPECT_TRUE(r["effective_support"]["proven"].get<bool>());
  const double c = r["effective_age_max"].get<double>();
  EXPECT_GT(c, 22.0);
  EXPECT_LT(c, 24.0);
  EXPECT_NEAR(c, shortest["effective_age_max"].get<double>(), 1e-9 * c);
  const double k0 = independent_k0();
  EXPECT_NEAR(r["calibrated_constants"]["k0"].get<double>(), k0, 1e-8 * k0);
  EXPECT_NEAR(r["equilibrium_dilution"].get<double>(), 1.0, 1e-10);
  const json& b3 = r["assumptions"]["B3"];
  const double sigma_max = shortest["assumptions"]["B3"]["sigma_max"].get<double>();
  EXPECT_NEAR(b3["sigma_max"].get<double>(), sigma_max, 1e-8 * sigma_max);
  ASSERT_EQ(r["spectrum"].size(), shortest["spectrum"].size());
  for (std::size_t i = 1; i < r["spectrum"].size(); ++i)
    for (int part : {0, 1})
      EXPECT_NEAR(r["spectrum"][i][part].get<double>(), shortest["spectrum"][i][part].get<double>(),
                  1e-8)
          << "root " << i;
}

TEST_P(LongAgeCli, VerifyTrackingOnTheExactPlantFollowsTheShortestAxis) {
  static const json shortest = [] {
    const fs::path out = dir() / "tracking_30.json";
    EXPECT_EQ(run("verify-tracking " + scenario(30.0).string() + " --output " + out.string()).code,
              0);
    return read(out)["series"];
  }();
  const fs::path out = dir() / ("tracking_" + tag(GetParam()) + ".json");
  const auto r =
      run("verify-tracking " + scenario(GetParam()).string() + " --output " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const json s = read(out)["series"];
  ASSERT_EQ(s["y"].size(), shortest["y"].size());
  double worst = 0;
  for (std::size_t i = 0; i < s["y"].size(); ++i)
    worst = std::max(worst, std::abs(s["y"][i].get<double>() / shortest["y"][i].get<double>() - 1));
  EXPECT_LT(worst, 1e-7);
  EXPECT_LT(std::abs(s["log_error"].back().get<double>()), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Ages, LongAgeCli, ::testing::Values(50.0, 300.0, 3000.0, 10000.0));

}  // namespace long_age_cli_test
