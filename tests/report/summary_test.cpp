// summary.md says what was planned, whether it is in the class, the rate and
// its limiting term, tracking per plant, and embeds the figures; summary.json
// carries the same numbers.
#include <gtest/gtest.h>

#include <yieldtrack/report/summary.h>

namespace yieldtrack::report {
namespace {

SummaryInput example() {
  SummaryInput input;
  input.source = "examples/pipeline/paper_startup.json";
  PlanOutcome plan;
  plan.kind = "transition";
  plan.objective = "min_time";
  plan.horizon = 2.55;
  plan.from = 1;
  plan.to = 3;
  plan.objective_value = 2.55;
  plan.margin = 0.05;
  plan.sup_ratio = 0.45;
  plan.inf_ratio = 0.0;
  plan.lower_limit = -0.5;
  plan.upper_limit = 0.5;
  plan.in_class = true;
  plan.solver_status = "Solve_Succeeded";
  plan.iterations = 17;
  input.plan = plan;
  Certificate c;
  c.valid = true;
  c.rate = 0.0812;
  c.rate_supremum = 0.1;
  c.state_decay_rate = 0.0203;
  c.binding = "reference";
  c.terms.observer = 0.3;
  c.terms.internal = 1.9;
  c.terms.reference = 0.1;
  input.certificate = c;
  PlantOutcome exact;
  exact.plant = "characteristics";
  exact.final_abs_error = 1e-9;
  exact.settling_time = 4.2;
  PlantOutcome galerkin;
  galerkin.plant = "galerkin";
  galerkin.mean_residual = 0.049;
  galerkin.warnings = {"spurious eigenvalue -7.1"};
  input.plants = {exact, galerkin};
  input.figures = {{"Tracking", "tracking.svg"}, {"Reference", "reference.svg"}};
  return input;
}

TEST(Summary, MarkdownStatesPlanClassRateAndTracking) {
  const std::string md = summary_markdown(example());
  for (const char* piece :
       {"transition y_ref: 1 -> 3", "`min_time`", "It is in the validity class Y", "margin 0.05",
        "L(y_ref) = 0.0812", "the reference margin (mu1)", "| characteristics |", "| galerkin |",
        "4.2", "spurious eigenvalue", "![Tracking](tracking.svg)", "![Reference](reference.svg)"}) {
    EXPECT_NE(md.find(piece), std::string::npos) << piece << "\n" << md;
  }
}

TEST(Summary, TablesCarryTheModelsUnits) {
  SummaryInput input = example();
  ProductionOutcome production;
  production.plant = "characteristics";
  production.planned.harvest = 53.67;
  production.achieved.harvest = 49.53;
  production.achieved.capacity_violations.emplace();
  production.planned.capacity_violations.emplace();
  input.production = {production};
  const std::string plain = summary_markdown(input);
  EXPECT_NE(plain.find("| settling (1 %) | observed decay |"), std::string::npos) << plain;
  EXPECT_NE(plain.find("| harvest int D y dt | characteristics |"), std::string::npos);
  input.units = {"h", "g/L"};
  const std::string md = summary_markdown(input);
  for (const char* piece : {"| settling (1 %) [h] | observed decay [1/h] |",
                            "| harvest int D y dt [g/L] | characteristics | 53.67 | 49.53 |",
                            "| y outside [y_min, y_max], t in h | characteristics | none | none |"})
    EXPECT_NE(md.find(piece), std::string::npos) << piece << "\n" << md;
}

TEST(Summary, InvalidCertificateGivesItsReasons) {
  SummaryInput input = example();
  input.certificate->valid = false;
  input.certificate->reasons = {"B2 fails: sup y'/y = 2.5 > 0.5"};
  input.plan->in_class = false;
  const std::string md = summary_markdown(input);
  EXPECT_NE(md.find("No certificate: B2 fails"), std::string::npos) << md;
  EXPECT_NE(md.find("NOT in the validity class"), std::string::npos) << md;
}

TEST(Summary, JsonCarriesTheSameNumbers) {
  const nlohmann::json j = summary_json(example());
  EXPECT_DOUBLE_EQ(j["certificate"]["rate"].get<double>(), 0.0812);
  EXPECT_EQ(j["certificate"]["binding"], "reference");
  EXPECT_EQ(j["plan"]["in_class"], true);
  EXPECT_EQ(j["plants"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["plants"][0]["settling_time"].get<double>(), 4.2);
  EXPECT_TRUE(j["plants"][1]["settling_time"].is_null());
  EXPECT_EQ(j["figures"][1]["file"], "reference.svg");
}

}  // namespace
}  // namespace yieldtrack::report
