// The plan JSON: the shipped examples parse to the intended requests, and bad
// input is rejected with the JSON path of the offending field.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/io/examples_dir.h"
#include "tests/model/input_error.h"
#include <yieldtrack/io/plan_json.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {
namespace {

using testing::kExamples;

TEST(PlanJson, ExamplesParse) {
  const io::PlanSpec min_time = io::load_plan_file(kExamples / "planner/startup_min_time.json");
  EXPECT_EQ(min_time.request.kind, PlanKind::kTransition);
  EXPECT_EQ(min_time.request.objective, PlanObjectiveType::kMinTime);
  EXPECT_EQ(min_time.request.from, 1.0);
  EXPECT_EQ(min_time.request.to, 3.0);
  EXPECT_EQ(*min_time.request.margin, 0.05);
  EXPECT_EQ(min_time.model.dilution_max, 1.5);
  const io::PlanSpec harvest = io::load_plan_file(kExamples / "planner/periodic_harvest.json");
  EXPECT_EQ(harvest.request.kind, PlanKind::kPeriodic);
  EXPECT_EQ(harvest.request.objective, PlanObjectiveType::kHarvest);
  EXPECT_NEAR(harvest.request.weight(0.5), 1.8, 1e-14);  // 1 + 0.8 sin(pi/2)
  EXPECT_EQ(*harvest.request.y_max, 3.0);
  const io::PlanSpec demand = io::load_plan_file(kExamples / "planner/seasonal_demand.json");
  EXPECT_EQ(demand.request.objective, PlanObjectiveType::kDemand);
  EXPECT_NEAR(demand.request.demand(0.0), 2.2, 1e-14);
  EXPECT_EQ(*demand.request.slew, 0.5);
  const io::PlanSpec margin = io::load_plan_file(kExamples / "planner/startup_margin.json");
  EXPECT_EQ(margin.request.objective, PlanObjectiveType::kMargin);
  EXPECT_EQ(margin.request.horizon, 5.0);
}

io::Json base_plan() {
  return io::parse_json_text(R"({"model": "../paper/model.json", "kind": "transition",
      "horizon": 5, "from": 1, "to": 3, "knots": 8, "objective": {"type": "margin"}})",
                             "plan");
}

std::string plan_error_field(const io::Json& json, const std::string& path = "plan") {
  return testing::error_field_of([&] { io::parse_plan(json, kExamples / "planner", path); });
}

TEST(PlanJson, BadInputNamesTheJsonPath) {
  EXPECT_EQ(plan_error_field(base_plan()), "no error");
  io::Json bad = base_plan();
  bad["equilibrium_interval"] = {1.1, 0.9};  // inverted
  EXPECT_EQ(plan_error_field(bad), "plan.equilibrium_interval");
  bad = base_plan(), bad["equilibrium_interval"] = {0.5, 1.0};  // no admissible slope above 0
  EXPECT_EQ(plan_error_field(bad), "plan.equilibrium_interval");
  bad = base_plan(), bad["bounds"] = {{"y_min", 2.0}, {"y_max", 1.5}};  // inverted
  EXPECT_EQ(plan_error_field(bad), "plan.bounds");
  bad = base_plan(), bad["bounds"] = {{"y_min", 1.5}, {"y_max", 4}};  // from outside
  EXPECT_EQ(plan_error_field(bad), "plan.from");
  bad = base_plan(), bad["knots"] = 2;
  EXPECT_EQ(plan_error_field(bad), "plan.knots");
  bad = base_plan(), bad["knots"] = 7.5;
  EXPECT_EQ(plan_error_field(bad), "plan.knots");
  bad = base_plan(), bad["kind"] = "steady";
  EXPECT_EQ(plan_error_field(bad), "plan.kind");
  bad = base_plan(), bad["objective"] = {{"type", "harvest"}, {"weight", "1+sin(2*pi*t"}};
  EXPECT_EQ(plan_error_field(bad), "plan.objective.weight");
  bad = base_plan(), bad["objective"] = {{"type", "harvest"}, {"weight", "1+price*t"}};
  EXPECT_EQ(plan_error_field(bad), "plan.objective.weight");  // undefined name
  bad = base_plan(), bad["objective"] = {{"type", "yield"}, {"weight", "sqrt(t-1)"}};
  EXPECT_EQ(plan_error_field(bad), "plan.objective.weight");  // nan on [0, 1)
  bad = base_plan(), bad["objective"] = {{"type", "demand"}};
  EXPECT_EQ(plan_error_field(bad), "plan.objective.demand");
  bad = base_plan(), bad["objective"] = {{"type", "fastest"}};
  EXPECT_EQ(plan_error_field(bad), "plan.objective.type");
  bad = base_plan(), bad["margin"] = 0.7;
  EXPECT_EQ(plan_error_field(bad), "plan.margin");
  bad = base_plan(), bad["slew"] = -1;
  EXPECT_EQ(plan_error_field(bad), "plan.slew");
  bad = base_plan(), bad["colour"] = "red";
  EXPECT_EQ(plan_error_field(bad), "plan.colour");
  bad = base_plan(), bad.erase("horizon");
  EXPECT_EQ(plan_error_field(bad), "plan.horizon");
  bad = base_plan(), bad["model"] = "missing.json";
  EXPECT_EQ(plan_error_field(bad), "plan.model");
  bad = base_plan(), bad["kind"] = "periodic";  // periodic with from/to
  EXPECT_EQ(plan_error_field(bad), "plan.from");
  EXPECT_EQ(plan_error_field(bad, ""), "from");
}

TEST(PlanJson, PlanFromSpecPlansOnTheModelsEquilibrium) {
  io::PlanSpec spec = io::parse_plan(base_plan(), kExamples / "planner");
  spec.request.knots = 16;
  const PlannedReference planned = io::plan_from_spec(spec);
  ASSERT_TRUE(planned.summary.ok) << planned.summary.full_report();
  EXPECT_NEAR(planned.dilution, 1.0, 1e-9);  // the paper's calibration: D* = 1
  EXPECT_GT(planned.summary.margin, 0.225);
}

}  // namespace
}  // namespace yieldtrack
