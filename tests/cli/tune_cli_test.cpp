// `yieldtrack tune` end to end: the objective improves and the tuned gains
// keep a valid certificate; progress goes to stderr unless --quiet.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/certificate_cli_util.h"

namespace {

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
  EXPECT_GT(fs::file_size(err), 0u);  // progress lines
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

TEST(TuneCli, BadRangesAndObjectiveExitTwo) {
  EXPECT_EQ(run("tune " + example("transition.json") + " --l1-range 5,1"), 2);
  EXPECT_EQ(run("tune " + example("transition.json") + " --gamma-range x"), 2);
  EXPECT_EQ(run("tune " + example("transition.json") + " --objective fastest"), 2);
}

}  // namespace
