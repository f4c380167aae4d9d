// `yieldtrack tune` end to end: the objective improves and the tuned gains
// keep a valid certificate; progress goes to stderr unless --quiet.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/certificate_cli_util.h"

namespace tune_cli_test {

using namespace yieldtrack::testing_cli;

TEST(TuneCli, GuaranteedRateImprovesOnConstantReference) {
  fs::path out = output("guaranteed.json"), err = output("guaranteed.err");
  ASSERT_EQ(run("tune " + example("certify_constant.json") + " --max-evaluations 120 --output " +
                    out.string(),
                "> /dev/null 2> " + err.string()),
            0);
  Json t = read(out).at("tuning");
  EXPECT_EQ(t["objective"], "guaranteed_rate");
  EXPECT_GT(t["tuned"]["objective"].get<double>(), 1.2 * t["initial"]["objective"].get<double>());
  EXPECT_TRUE(t["tuned"]["valid"].get<bool>());
  EXPECT_TRUE(t["certificate"]["valid"].get<bool>());
  // The "controller" block pasted into the scenario: certify, a second path
  // through the program, finds the rate tune reported for those gains.
  const Json controller = read(out).at("controller");
  EXPECT_DOUBLE_EQ(controller["gamma"].get<double>(), t["tuned"]["gains"]["gamma"].get<double>());
  Json scenario = read(example("certify_constant.json"));
  scenario["controller"] = controller;
  scenario["model"] = example("model.json");
  const fs::path pasted = output("pasted.json"), certified = output("pasted_certificate.json");
  std::ofstream(pasted) << scenario.dump();
  ASSERT_EQ(run("certify " + pasted.string() + " --output " + certified.string()), 0);
  EXPECT_NEAR(read(certified)["certificate"]["rate"].get<double>(),
              t["tuned"]["rate"].get<double>(), 1e-9);
}

TEST(TuneCli, SimulatedIseImprovesQuietly) {
  fs::path out = output("simulated.json"), err = output("simulated.err");
  ASSERT_EQ(run("tune " + example("certify_transition.json") +
                    " --objective simulated --max-evaluations 25 --quiet --output " + out.string(),
                "> /dev/null 2> " + err.string()),
            0);
  Json t = read(out).at("tuning");
  EXPECT_EQ(t["direction"], "minimise");
  EXPECT_LT(t["tuned"]["objective"].get<double>(), t["initial"]["objective"].get<double>());
  EXPECT_TRUE(t["tuned"]["valid"].get<bool>());
  EXPECT_EQ(fs::file_size(err), 0u);
}

// A scenario with an uncertainty box is tuned for its nominal plant, and
// says so; without a box there is no such warning.
TEST(TuneCli, AnUncertaintyBoxIsNamedAsNotUsed) {
  Json scenario = read(example("certify_transition.json"));
  scenario["model"] = example("model.json");
  scenario["uncertainty"] = {{"constants", {{"mu", {0.09, 0.11}}}}};
  const fs::path boxed = output("tune_boxed.json"), out = output("tune_boxed_out.json");
  std::ofstream(boxed) << scenario.dump();
  ASSERT_EQ(run("tune " + boxed.string() + " --max-evaluations 5 --quiet --output " + out.string(),
                "> /dev/null"),
            0);
  const Json warnings = read(out).at("tuning").at("warnings");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].get<std::string>().find("mu ∈ [0.09, 0.11]) is not used by tuning"),
            std::string::npos)
      << warnings;
  const fs::path plain = output("tune_plain_out.json");
  ASSERT_EQ(run("tune " + example("certify_transition.json") +
                    " --max-evaluations 5 --quiet --output " + plain.string(),
                "> /dev/null"),
            0);
  EXPECT_TRUE(read(plain).at("tuning").at("warnings").empty());
}

TEST(TuneCli, BadRangesAndObjectiveExitTwo) {
  EXPECT_EQ(run("tune " + example("transition.json") + " --l1-range 5,1"), 2);
  EXPECT_EQ(run("tune " + example("transition.json") + " --gamma-range x"), 2);
  EXPECT_EQ(run("tune " + example("transition.json") + " --objective fastest"), 2);
}

}  // namespace tune_cli_test
