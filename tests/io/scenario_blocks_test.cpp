// The blocks the scenario and the pipeline share: the pipeline's old keys
// are aliases that read to the same typed values as the scenario's keys;
// misspelt keys name the key they probably meant; overflowing numbers name
// their JSON path; table ages outside [0, A] are errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/io/examples_dir.h"
#include "tests/model/input_error.h"
#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/pipeline_json.h>
#include <yieldtrack/io/scenario_blocks.h>

namespace yieldtrack::io {
namespace {

using testing::kExamples;

TEST(ScenarioBlocks, ObserverGainsAndL1L2AreOneThing) {
  const ControllerOptions a =
      parse_controller(Json::parse(R"({"gamma": 3, "observer_gains": [5, 9]})"), "controller");
  const ControllerOptions b =
      parse_controller(Json::parse(R"({"gamma": 3, "l1": 5, "l2": 9})"), "controller");
  EXPECT_EQ(a.gains.l1, 5.0);
  EXPECT_EQ(a.gains.l2, 9.0);
  EXPECT_EQ(b.gains.l1, a.gains.l1);
  EXPECT_EQ(b.gains.l2, a.gains.l2);
  const InputError both = testing::input_error([] {
    parse_controller(Json::parse(R"({"observer_gains": [5, 9], "l2": 9})"), "controller");
  });
  EXPECT_EQ(both.field(), "controller.observer_gains");
}

TEST(ScenarioBlocks, PipelineAliasesReadLikeTheScenarioKeys) {
  // The shipped pipeline uses the old keys; the same file with the scenario's keys.
  const Json old_form = read_json_file(kExamples / "pipeline" / "paper_startup.json");
  Json new_form = old_form;
  new_form.erase("project_initial_profile");
  new_form.erase("galerkin");
  new_form.erase("plants");
  new_form["initial_profile"] = {{"formula", "exp(-1.3*a)"}, {"make_compatible", true}};
  new_form["simulation"]["basis"] = "paper";
  new_form["simulation"]["pairs"] = 2;
  new_form["plants"] = {"galerkin", "characteristics"};
  const auto dir = kExamples / "pipeline";
  const PipelineSpec a = parse_pipeline(old_form, dir, "old");
  const PipelineSpec b = parse_pipeline(new_form, dir, "new");
  EXPECT_TRUE(a.initial_profile.make_compatible);
  EXPECT_EQ(a.initial_profile.make_compatible, b.initial_profile.make_compatible);
  for (double x : {0.0, 0.7, 1.9})
    EXPECT_EQ((*a.initial_profile.function)(x), (*b.initial_profile.function)(x));
  EXPECT_EQ(a.plant_options.galerkin.pairs, b.plant_options.galerkin.pairs);
  EXPECT_EQ(a.plants, b.plants);
  EXPECT_EQ(a.controller.gains.l2, 8.0);
}

TEST(ScenarioBlocks, PipelineAcceptsUpwindAndAPlantModel) {
  Json json = read_json_file(kExamples / "pipeline" / "paper_startup.json");
  json["plants"] = {"upwind"};
  json["plant_model"] = "../paper/model_table.json";
  const PipelineSpec spec = parse_pipeline(json, kExamples / "pipeline", "x");
  EXPECT_EQ(spec.plants, std::vector<std::string>{"upwind"});
  ASSERT_TRUE(spec.plant_model.has_value());
  EXPECT_TRUE(spec.plant_model->birth_kernel.is_table());
  json["plants"] = {"upwind", "galerkin", "upwind"};
  EXPECT_EQ(
      testing::input_error([&] { parse_pipeline(json, kExamples / "pipeline", "x"); }).field(),
      "plants[2]");
}

TEST(JsonReader, MisspeltKeySuggestsTheKnownOne) {
  Json model = read_json_file(kExamples / "paper" / "model.json");
  model["mortalty"] = model["mortality"];
  model.erase("mortality");
  const InputError e = testing::input_error([&] { parse_model_spec(model, "model"); });
  EXPECT_EQ(e.field(), "model.mortalty");
  EXPECT_EQ(e.rule(), "unknown key mortalty; did you mean mortality?");
  model["mortality"] = "mu";  // both present: the stray key is unknown, with the suggestion
  EXPECT_EQ(testing::input_error([&] { parse_model_spec(model, "model"); }).rule(),
            "unknown key mortalty; did you mean mortality?");
  EXPECT_EQ(closest_key("zzz", {"mortality", "age_max"}), "");
}

TEST(JsonReader, OverflowNamesThePath) {
  const InputError e = testing::input_error(
      [] { parse_json_text(R"({"simulation": {"metrics_after": [0, 1e999]}})", "s.json"); });
  EXPECT_EQ(e.field(), "simulation.metrics_after[1]");
  EXPECT_EQ(e.value(), "1e999");
}

TEST(ModelTables, AgesOutsideTheAgeAxisAreErrors) {
  Json model = read_json_file(kExamples / "paper" / "model.json");
  model["output_weight"] = {{"a", {0, 1, 2.5}}, {"value", {1, 1, 1}}};
  const InputError e = testing::input_error([&] { build_model(parse_model_spec(model, "model")); });
  EXPECT_EQ(e.field(), "model.output_weight.a[2]");
  EXPECT_EQ(e.value(), "2.5");
}

}  // namespace
}  // namespace yieldtrack::io
