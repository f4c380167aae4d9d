// The class Y through the commands: a bump 2e-6 wide between the samples
// (constant_after and periodic tails) is NOT in class, `certify` says NOT
// VALID and `verify-tracking` refuses to run it (exit 2); a benign periodic
// formula is proven, with the method and the brackets in the JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "tests/cli/certificate_cli_util.h"

namespace class_y_cli_test {

using namespace yieldtrack::testing_cli;

// A scenario on the paper's model with a formula reference.
fs::path formula_scenario(const std::string& name, const std::string& y, const std::string& tail) {
  const Json scenario = {
      {"model", example("model.json")},
      {"initial_profile", {{"equilibrium", 2}}},
      {"reference", {{"type", "formula"}, {"y", y}, {"tail", tail}, {"tail_time", 10}}},
      {"simulation", {{"horizon", 10}}}};
  const fs::path file = output(name + ".json");
  std::ofstream(file) << scenario.dump();
  return file;
}

TEST(ClassYCli, ABumpBetweenTheSamplesIsNotValid) {
  for (const auto& [tail, y] :
       {std::pair{"constant_after", "1 + 0.5*exp(-((t-3.3)/1e-6)^2)"},
        std::pair{"periodic", "1 + 0.5*exp(-(10*sin(pi*(t-3.3)/10)/(pi*1e-6))^2)"}}) {
    const fs::path scenario = formula_scenario(std::string("bump_") + tail, y, tail);
    const fs::path out = output(std::string("bump_") + tail + "_certificate.json");
    ASSERT_EQ(run("certify " + scenario.string() + " --output " + out.string()), 0) << tail;
    const Json j = read(out);
    EXPECT_FALSE(j["certificate"]["valid"].get<bool>()) << tail;
    EXPECT_NE(j["certificate"]["reasons"][0].get<std::string>().find("B2 fails"),
              std::string::npos);
    const Json& v = j["validity"];
    EXPECT_FALSE(v["in_class"].get<bool>());
    EXPECT_TRUE(v["proven"].get<bool>());
    EXPECT_GT(v["sup_ratio"].get<double>(), 3e5);  // far above the limit 0.5
    EXPECT_LE(v["sup_ratio_bracket"][0].get<double>(), v["sup_ratio_bracket"][1].get<double>());
    const fs::path result = output(std::string("bump_") + tail + "_result.json");
    fs::remove(result);
    EXPECT_EQ(run("verify-tracking " + scenario.string() + " --output " + result.string()), 2);
    EXPECT_FALSE(fs::exists(result));
  }
}

TEST(ClassYCli, ABenignPeriodicFormulaIsProvenAndValid) {
  const fs::path scenario = formula_scenario("benign", "2 + 0.5*sin(2*pi*t/10)", "periodic");
  const fs::path out = output("benign_certificate.json");
  ASSERT_EQ(run("certify " + scenario.string() + " --output " + out.string()), 0);
  const Json j = read(out);
  EXPECT_TRUE(j["certificate"]["valid"].get<bool>());
  const Json& v = j["validity"];
  EXPECT_TRUE(v["proven"].get<bool>());
  EXPECT_NE(v["method"].get<std::string>().find("interval branch and bound on the formula tree"),
            std::string::npos);
  const double closed = 0.2 * 3.141592653589793 / std::sqrt(15.0);  // sup of v'
  EXPECT_LE(v["sup_ratio_bracket"][0].get<double>(), closed);
  EXPECT_GE(v["sup_ratio_bracket"][1].get<double>(), closed);
  EXPECT_NEAR(v["sup_ratio"].get<double>(), closed, 1e-6);
  EXPECT_GT(v["boxes"].get<int>(), 0);
}

}  // namespace class_y_cli_test
