// The sharp asymptotic rate end to end: `certify` and `verify-tracking` report
// the same `asymptotic_rate`; `tune --rate` writes a controller block that,
// pasted into the scenario, makes the exact plant's error decay at that rate.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/certificate_cli_util.h"

namespace sharp_rate_cli_test {

using namespace yieldtrack::testing_cli;

TEST(SharpRateCli, CertifyAndVerifyReportTheSameRate) {
  fs::path cert = output("sharp_cert.json"), result = output("sharp_result.json");
  ASSERT_EQ(run("certify " + example("transition.json") + " --output " + cert.string()), 0);
  ASSERT_EQ(run("verify-tracking " + example("transition.json") + " --output " + result.string()),
            0);
  Json a = read(cert)["certificate"]["asymptotic_rate"];
  Json b = read(result)["asymptotic_rate"];
  EXPECT_EQ(a, b);
  EXPECT_NEAR(a["value"].get<double>(), 2.0, 1e-9);  // eig M = {-2, -2 +- 2j}
  EXPECT_EQ(a["limited_by"], "controller");
  EXPECT_NEAR(a["spectral_gap"].get<double>(), 2.0169, 1e-4);  // the paper's s = -2.02 +- 4.41j
  EXPECT_NEAR(a["controller_rate"].get<double>(), 2.0, 1e-9);
  double observed = read(result)["metrics"]["decay_rate"].get<double>();
  EXPECT_NEAR(observed / 2.0, 1.0, 0.01);
}

TEST(SharpRateCli, PlacedGainsPastedIntoTheScenarioGiveTheRate) {
  fs::path tuned = output("placed.json"), scenario = output("placed_scenario.json"),
           result = output("placed_result.json");
  ASSERT_EQ(run("tune " + example("transition.json") + " --rate 1.5 --output " + tuned.string()),
            0);
  Json controller = read(tuned)["controller"];
  EXPECT_NEAR(controller["gamma"].get<double>(), 1.5, 1e-12);
  Json s = read(example("transition.json"));
  s["controller"] = controller;
  s["model"] = example("model.json");
  std::ofstream(scenario) << s.dump();
  ASSERT_EQ(run("verify-tracking " + scenario.string() + " --output " + result.string()), 0);
  Json r = read(result);
  EXPECT_NEAR(r["asymptotic_rate"]["value"].get<double>(), 1.5, 1e-9);
  ASSERT_TRUE(r["metrics"]["decay_rate"].is_number());
  EXPECT_NEAR(r["metrics"]["decay_rate"].get<double>() / 1.5, 1.0, 0.01);
}

TEST(SharpRateCli, RateAtOrAboveTheSpectralGapIsRefused) {
  fs::path out = output("too_fast.json"), text = output("too_fast.txt");
  fs::remove(out);
  EXPECT_EQ(run("tune " + example("transition.json") + " --rate 2.5 --output " + out.string(),
                "> " + text.string() + " 2>&1"),
            2);
  EXPECT_FALSE(fs::exists(out));
  std::ifstream in(text);
  std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(message.find("--rate"), std::string::npos) << message;
  EXPECT_NE(message.find("2.01689"), std::string::npos) << message;
}

}  // namespace sharp_rate_cli_test
