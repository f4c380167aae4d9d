// `yieldtrack certify` end to end: the JSON keys, the paper's figures, invalid
// certificates still exit 0, bad options exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/certificate_cli_util.h"

namespace certify_cli_test {

using namespace yieldtrack::testing_cli;

TEST(CertifyCli, PaperTransitionKeysAndFigures) {
  fs::path out = output("transition.json");
  ASSERT_EQ(run("certify " + example("transition.json") + " --output " + out.string()), 0);
  Json c = read(out).at("certificate");
  for (const char* key : {"valid", "reasons", "rate", "rate_supremum", "state_decay_rate", "terms",
                          "binding", "parameters"}) {
    EXPECT_TRUE(c.contains(key)) << key;
  }
  for (const char* key : {"observer", "internal", "reference"}) {
    EXPECT_TRUE(c["terms"].contains(key)) << key;
  }
  for (const char* key : {"p1", "p2", "sigma", "lambda", "M", "alpha1", "alpha2"}) {
    EXPECT_TRUE(c["parameters"].contains(key)) << key;
  }
  EXPECT_TRUE(c["valid"].get<bool>());
  EXPECT_EQ(c["binding"], "reference");
  EXPECT_NEAR(c["terms"]["observer"].get<double>(), 0.1814, 5e-4);
  EXPECT_NEAR(c["terms"]["internal"].get<double>(), 0.7727, 5e-4);
  EXPECT_NEAR(c["terms"]["reference"].get<double>(), 0.1497, 5e-4);
  EXPECT_NEAR(c["rate_supremum"].get<double>(), 0.1497, 5e-4);
  EXPECT_NEAR(c["state_decay_rate"].get<double>(), c["rate"].get<double>() / 4, 1e-12);
}

TEST(CertifyCli, CheckSimulationReportsNoViolation) {
  fs::path out = output("check.json");
  ASSERT_EQ(run("certify " + example("certify_transition.json") + " --check-simulation --output " +
                out.string()),
            0);
  Json j = read(out);
  ASSERT_TRUE(j.contains("lyapunov_check"));
  Json l = j["lyapunov_check"];
  EXPECT_TRUE(l["ok"].get<bool>());
  EXPECT_EQ(l["V_GES"]["violations"], 0);
  EXPECT_EQ(l["comparison"]["violations"], 0);
  EXPECT_GT(l["observed_V_decay"].get<double>(), l["guaranteed_V_decay"].get<double>());
}

TEST(CertifyCli, PrintedPeriodicIsNotValidButSucceeds) {
  fs::path out = output("printed.json");
  ASSERT_EQ(run("certify " + example("periodic_printed.json") + " --output " + out.string()), 0);
  Json c = read(out).at("certificate");
  EXPECT_FALSE(c["valid"].get<bool>());
  ASSERT_FALSE(c["reasons"].empty());
  EXPECT_NE(c["reasons"][0].get<std::string>().find("B2"), std::string::npos);
}

TEST(CertifyCli, BadOptionsExitTwo) {
  EXPECT_EQ(run("certify " + example("transition.json") + " --target-fraction 1.5"), 2);
  EXPECT_EQ(run("certify " + example("transition.json") + " --alpha2 -1"), 2);
  EXPECT_EQ(run("certify /nonexistent/scenario.json"), 2);
}

// A fixed analysis parameter outside what the proof admits is a bad option:
// exit 2 naming it and the bound, nothing written (not a meaningless rate).
TEST(CertifyCli, UserParametersBelowTheProofAreBadOptions) {
  fs::path out = output("fixed.json"), err = output("fixed.err");
  fs::remove(out);
  EXPECT_EQ(
      run("certify " + example("transition.json") + " --sigma 0.5 --M 1 --output " + out.string(),
          "> /dev/null 2> " + err.string()),
      2);
  EXPECT_FALSE(fs::exists(out));
  std::ifstream in(err);
  const std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(message.find("--M = 1: must exceed e^{2 sigma A} beta2 / sigma"), std::string::npos)
      << message;
}

}  // namespace certify_cli_test
