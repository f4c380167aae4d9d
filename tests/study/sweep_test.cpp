// run_sweep: a gain sweep shares one plant and gives, case by case, what
// verify_tracking gives for the substituted scenario; the files are the same
// for 1 and 3 threads; a resumed sweep redoes only the missing cases and ends
// with the same files.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "tests/study/sweep_fixtures.h"
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/study/case_runner.h>
#include <yieldtrack/study/design.h>
#include <yieldtrack/study/sweep.h>
#include <yieldtrack/tracker/certificate_scenario.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack::study {
namespace {

namespace fs = std::filesystem;

SweepSpec gain_sweep() {
  Json json = Json::parse(R"({"vary": [
      {"path": "controller.gamma", "values": [1, 2, 4]},
      {"path": "controller.observer_gains[0]", "range": [3, 5], "count": 3}]})");
  json["base"] = testing::small_scenario();
  return parse_sweep_spec(json, ".");
}

SweepSummary run(const SweepSpec& spec, const fs::path& dir, int threads, bool resume = false,
                 std::vector<long>* order = nullptr) {
  SweepOptions options;
  options.out_dir = dir;
  options.threads = threads;
  options.resume = resume;
  options.figures = false;
  if (order) options.on_case = [order](const CaseResult& c) { order->push_back(c.index); };
  return run_sweep(spec, options);
}

// On 2 threads, each case's metrics into `metrics` by index.
SweepSummary run_collecting(const SweepSpec& spec, const fs::path& dir,
                            std::map<long, Json>& metrics) {
  SweepOptions options;
  options.out_dir = dir;
  options.threads = 2;
  options.figures = false;
  options.on_case = [&metrics](const CaseResult& c) { metrics[c.index] = c.metrics; };
  return run_sweep(spec, options);
}

TEST(Sweep, GainSweepSharesOnePlantAndMatchesVerifyTracking) {
  const SweepSpec spec = gain_sweep();
  testing::ScratchDir dir("sweep_gain");
  const SweepSummary summary = run(spec, dir.path, 2);
  EXPECT_EQ(summary.cases, 9);
  EXPECT_EQ(summary.by_status.at("ok"), 9);
  EXPECT_EQ(summary.plants_built, 1u);
  // Independent of the sweep machinery: the scenario of case 5 run directly.
  const std::vector<Json> values = case_values(spec, 5);
  const Scenario scenario = io::parse_scenario(case_json(spec, values), ".");
  EXPECT_EQ(scenario.controller.gains.gamma, 2.0);
  EXPECT_EQ(scenario.controller.gains.l1, 5.0);
  const VerificationResult direct = verify_tracking(scenario);
  const std::string csv = testing::read_text(dir.path / "cases.csv");
  const Json row5 = Json(std::abs(direct.run.log_error.back()));
  EXPECT_NE(csv.find("\n5,2,5.0,ok,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(row5.dump()), std::string::npos) << csv;
}

TEST(Sweep, FilesAreTheSameForOneAndThreeThreads) {
  const SweepSpec spec = gain_sweep();
  testing::ScratchDir one("sweep_one"), three("sweep_three");
  run(spec, one.path, 1);
  run(spec, three.path, 3);
  for (const char* file : {"cases.csv", "summary.json", "summary.md"})
    EXPECT_EQ(testing::read_text(one.path / file), testing::read_text(three.path / file)) << file;
}

TEST(Sweep, ResumeRedoesOnlyTheMissingCases) {
  const SweepSpec spec = gain_sweep();
  testing::ScratchDir full("sweep_full"), partial("sweep_partial");
  run(spec, full.path, 2);
  run(spec, partial.path, 2);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((partial.path / "journal.sqlite").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(
      sqlite3_exec(db, "delete from cases where \"case\" in (1, 4, 8)", nullptr, nullptr, nullptr),
      SQLITE_OK);
  sqlite3_close(db);
  fs::remove(partial.path / "cases.csv");
  std::vector<long> redone;
  const SweepSummary resumed = run(spec, partial.path, 2, true, &redone);
  std::sort(redone.begin(), redone.end());
  EXPECT_EQ(redone, (std::vector<long>{1, 4, 8}));
  EXPECT_EQ(resumed.resumed, 6);
  for (const char* file : {"cases.csv", "summary.json", "summary.md"})
    EXPECT_EQ(testing::read_text(full.path / file), testing::read_text(partial.path / file))
        << file;
}

TEST(Sweep, FailingCasesAreRecordedAndTheSweepGoesOn) {
  Json json = Json::parse(R"({"vary": [{"path": "controller.gamma", "values": [2, -1]}]})");
  json["base"] = testing::small_scenario();
  testing::ScratchDir dir("sweep_fail");
  const SweepSummary summary = run(parse_sweep_spec(json, "."), dir.path, 2);
  EXPECT_EQ(summary.by_status.at("ok"), 1);
  EXPECT_EQ(summary.by_status.at("input_error"), 1);
  EXPECT_NE(testing::read_text(dir.path / "cases.csv").find("1,-1,input_error,"),
            std::string::npos);
}

TEST(Sweep, ModelSweepRunsEachCaseOnItsOwnModel) {
  // The cases vary the model (inlined from its file) and x0: nothing of the
  // base's parse may be reused; each case must give what verify_tracking
  // gives for its substituted scenario run alone.
  Json json = Json::parse(R"json({"vary": [
      {"path": "model.constants.mu", "values": [0.08, 0.12]},
      {"path": "initial_profile.formula", "values": ["exp(-1.3 * a)", "exp(-a)"]}]})json");
  json["base"] = testing::small_scenario();
  json["base"]["initial_profile"] = {{"formula", "1"}, {"make_compatible", true}};
  const SweepSpec spec = parse_sweep_spec(json, ".");
  std::map<long, Json> metrics;
  testing::ScratchDir dir("sweep_model");
  const SweepSummary summary = run_collecting(spec, dir.path, metrics);
  EXPECT_EQ(summary.plants_built, 4u);
  std::vector<double> finals;
  for (long index = 0; index < 4; ++index) {
    const Scenario scenario = io::parse_scenario(case_json(spec, case_values(spec, index)), ".");
    const VerificationResult direct = verify_tracking(scenario);
    finals.push_back(std::abs(direct.run.log_error.back()));
    ASSERT_TRUE(metrics.contains(index));
    EXPECT_DOUBLE_EQ(metrics.at(index)["final_abs_log_error"].get<double>(), finals.back())
        << "case " << index;
  }
  std::sort(finals.begin(), finals.end());
  EXPECT_EQ(std::adjacent_find(finals.begin(), finals.end()), finals.end());  // 4 different runs
}

TEST(Sweep, ReferenceSweepChecksAndCertifiesEachCaseOnItsOwnReference) {
  // Cases with the same reference share one validity report; each case's
  // certificate must still be the one of its own reference, as certify_scenario
  // gives it for the substituted scenario run alone.
  Json json = Json::parse(R"({"certify": true, "vary": [
      {"path": "reference.duration", "values": [3, 4]},
      {"path": "controller.gamma", "values": [2, 3]}]})");
  json["base"] = testing::small_scenario();
  json["base"]["simulation"]["horizon"] = 10;
  const SweepSpec spec = parse_sweep_spec(json, ".");
  std::map<long, Json> metrics;
  testing::ScratchDir dir("sweep_reference");
  const SweepSummary summary = run_collecting(spec, dir.path, metrics);
  ASSERT_EQ(summary.by_status.at("ok"), 4);
  long valid = 0;
  for (long index = 0; index < 4; ++index) {
    const Scenario scenario = io::parse_scenario(case_json(spec, case_values(spec, index)), ".");
    const ScenarioCertificate direct = certify_scenario(scenario);
    valid += direct.certificate.valid;
    // D* of the case's plant: the paper model is calibrated to D* = 1
    EXPECT_NEAR(metrics.at(index)["equilibrium_dilution"].get<double>(), 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(metrics.at(index)["certificate.rate"].get<double>(), direct.certificate.rate)
        << "case " << index;
    EXPECT_EQ(metrics.at(index)["certificate.binding"], direct.certificate.binding);
  }
  // summary.json counts the cases whose certificate is VALID
  EXPECT_EQ(io::read_json_file(dir.path / "summary.json").at("certified").get<long>(), valid);
  // the reference binds the rate here: the two durations give different rates
  EXPECT_NE(metrics.at(0)["certificate.rate"], metrics.at(2)["certificate.rate"]);
}

}  // namespace
}  // namespace yieldtrack::study
