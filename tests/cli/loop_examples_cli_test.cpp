// The examples of the loop around the plant, run as a user runs them: what
// the certificate line and the result say they cover, and a reference fitted
// to a CSV schedule.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/cli/certificate_cli_util.h"

namespace loop_examples_cli_test {

using namespace yieldtrack::testing_cli;

std::string loop_example(const std::string& name) {
  return std::string(YIELDTRACK_SOURCE_DIR) + "/examples/loop/" + name;
}

// verify-tracking on an example: the printed summary and the result JSON.
struct CliRun {
  std::string stdout_text;
  Json result;
};

CliRun verify(const std::string& name) {
  const fs::path out = output("loop_" + name), text = output("loop_" + name + ".txt");
  EXPECT_EQ(run("verify-tracking " + loop_example(name) + " --output " + out.string(),
                "> " + text.string() + " 2>&1"),
            0);
  std::ifstream in(text);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return {buffer.str(), read(out)};
}

TEST(LoopExamplesCli, OpenLoopRunSaysTheCertificateIsTheFeedbackLawsOnly) {
  const CliRun open = verify("open_loop_robustness.json");
  EXPECT_NE(open.stdout_text.find(
                "  certificate (feedback law on this reference; this run is open loop, not "
                "covered) "),
            std::string::npos)
      << open.stdout_text;
  EXPECT_EQ(open.stdout_text.find("  certificate VALID"), std::string::npos);
  EXPECT_FALSE(open.result["certificate_covers"]["run"].get<bool>());
  EXPECT_EQ(open.result["certificate_covers"]["not_covered"], Json::array({"open loop"}));
  EXPECT_EQ(open.result["certificate_covers"]["law"], "feedback");

  const CliRun feedback = verify("feedback_robustness.json");  // the same plant, the feedback law
  EXPECT_TRUE(feedback.result["certificate_covers"]["run"].get<bool>());
  EXPECT_TRUE(feedback.result["certificate_covers"]["not_covered"].empty());
  EXPECT_EQ(feedback.stdout_text.find("not covered"), std::string::npos);
  // the certificate itself is the same: it is about the law, on the same reference and plant
  EXPECT_EQ(open.result["certificate"], feedback.result["certificate"]);
}

TEST(LoopExamplesCli, SensorAndPumpDeparturesAreListed) {
  const CliRun noisy = verify("noisy_sensor.json");
  const Json& covers = noisy.result["certificate_covers"];
  EXPECT_FALSE(covers["run"].get<bool>());
  ASSERT_EQ(covers["not_covered"].size(), 4u) << covers.dump();
  EXPECT_EQ(covers["not_covered"][0], "sampled data (T = 0.05)");
  EXPECT_EQ(covers["not_covered"][1], "measured with noise");
  EXPECT_EQ(covers["not_covered"][2], "measured late (delay 0.1)");
  EXPECT_EQ(covers["not_covered"][3], "slew-limited (1)");
}

TEST(LoopExamplesCli, TableReferenceIsFittedCheckedExactlyAndTracked) {
  const CliRun table = verify("table_reference.json");
  const Json& fit = table.result["reference"]["fit"];
  EXPECT_EQ(table.result["reference"]["type"], "table");
  EXPECT_EQ(fit["points"], 41);
  EXPECT_EQ(fit["source"], "startup_schedule.csv");
  // the CSV holds y = 2 + tanh((t - 5)/2) rounded to 4 decimals: the fit
  // cannot be closer than the rounding, and should not be much farther
  const double rounding = 0.5e-4;  // in y >= 1, so also in ln y
  EXPECT_GT(fit["max_abs_log_residual"].get<double>(), 0.1 * rounding);
  EXPECT_LT(fit["max_abs_log_residual"].get<double>(), 20 * rounding);
  EXPECT_LE(fit["rms_log_residual"].get<double>(), fit["max_abs_log_residual"].get<double>());
  EXPECT_TRUE(table.result["validity"]["exhaustive"].get<bool>());
  EXPECT_TRUE(table.result["validity"]["in_class"].get<bool>());
  // sup of y'/y of the sampled function: 0.5 sech^2(s)/(2 + tanh s), max at tanh s = -2 + sqrt 3
  const double th = -2 + std::sqrt(3.0), sup = 0.5 * (1 - th * th) / (2 + th);
  EXPECT_NEAR(table.result["validity"]["sup_ratio"].get<double>(), sup, 2e-3);
  EXPECT_NE(table.stdout_text.find("reference fit of 41 rows of startup_schedule.csv: 20 knot "
                                   "spans, smoothing 0; ln residual max "),
            std::string::npos)
      << table.stdout_text;
  EXPECT_LT(std::abs(table.result["series"]["log_error"].back().get<double>()), 1e-6);
}

// The number printed after `label` in a summary, and the word after it.
std::pair<double, std::string> printed_quantity(const std::string& text, const std::string& label) {
  const std::size_t at = text.find(label);
  if (at == std::string::npos) return {std::nan(""), ""};
  std::istringstream in(text.substr(at + label.size()));
  double value = std::nan("");
  std::string unit;
  in >> value >> unit;
  return {value, unit};
}

TEST(LoopExamplesCli, TerminalSummaryCarriesTheModelsUnits) {
  // examples/loop/model.json names {"time": "h", "biomass": "g/L"}
  const CliRun table = verify("table_reference.json");
  EXPECT_NE(table.stdout_text.find("\n  units: t in h, y in g/L, rates (D, D*, L, r) in 1/h\n"),
            std::string::npos)
      << table.stdout_text;
  // the printed settling time is the result's, in hours; the decay rate is in 1/h
  const auto [settling, time_unit] = printed_quantity(table.stdout_text, "settling time (1 %): ");
  EXPECT_EQ(time_unit, "h;");
  EXPECT_NEAR(settling, table.result["metrics"]["settling_time_1_percent"].get<double>(),
              1e-3 * settling);
  const auto [decay, rate_unit] = printed_quantity(table.stdout_text, "; decay rate ");
  EXPECT_EQ(rate_unit, "1/h;");
  EXPECT_GT(decay, 0);
  EXPECT_NE(table.stdout_text.find(", horizon 20 h\n"), std::string::npos);

  // a model without units prints bare numbers and no units line
  const CliRun bare = verify("feedback_robustness.json");
  EXPECT_EQ(bare.stdout_text.find("units:"), std::string::npos) << bare.stdout_text;
  EXPECT_NE(printed_quantity(bare.stdout_text, "; decay rate ").second, "1/h;");
  EXPECT_NE(bare.stdout_text.find("settling time (1 %): "), std::string::npos);
}

}  // namespace loop_examples_cli_test
