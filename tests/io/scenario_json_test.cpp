// Scenario JSON: the documented format is read into the typed Scenario, and
// each rule of the issue is enforced with the JSON path in the message.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/model/input_error.h"
#include <yieldtrack/io/result_json.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack::io {
namespace {

Json base_scenario() {
  return parse_json_text(R"json({
    "model": {"age_max": 2, "mortality": "mu", "birth_kernel": "k0*a*(2-a)",
              "output_weight": "1", "constants": {"mu": 0.1, "k0": 2},
              "dilution_bounds": [0.5, 1.5],
              "calibrate": {"constant": "k0", "equilibrium_dilution": 1}},
    "initial_profile": {"equilibrium": 1},
    "reference": {"type": "polynomial_transition", "from": 1, "to": 3, "duration": 5},
    "controller": {"gamma": 2, "observer_gains": [4, 8], "observer_initial": [0, 0.5],
                   "sample_period": 0},
    "simulation": {"plant": "characteristics", "horizon": 6, "output_step": 0.05}
  })json",
                         "scenario");
}

// The field named by the InputError that parsing `json` throws.
std::string scenario_error_field(const Json& json) {
  return testing::error_field_of([&] { parse_scenario(json, "."); });
}

TEST(ScenarioJson, ReadsTheDocumentedFormat) {
  Scenario s = parse_scenario(base_scenario(), ".");
  EXPECT_EQ(s.reference->type(), "polynomial_transition");
  EXPECT_DOUBLE_EQ(s.controller.gains.l2, 8);
  EXPECT_DOUBLE_EQ(s.controller.observer_initial(1), 0.5);
  EXPECT_DOUBLE_EQ(s.simulation.horizon, 6);
  EXPECT_FALSE(s.initial_profile.function.has_value());
  EXPECT_NEAR(s.reference->value(5), 3.0, 1e-15);
}

TEST(ScenarioJson, KnownBlocksAreTakenFromTheKnownScenarioAndTheOthersRead) {
  const Scenario base = parse_scenario(base_scenario(), ".");
  Json json = base_scenario();
  json["model"] = "no_such_model.json";  // not read: the known scenario's model is taken
  json["reference"] = {{"type", "no_such_type"}};
  json["controller"]["gamma"] = 3;
  KnownScenarioBlocks known;
  known.scenario = &base;
  known.models = known.initial_profile = known.reference = true;
  const Scenario s = parse_scenario(json, ".", known);
  EXPECT_EQ(s.reference, base.reference);  // the same immutable reference, shared
  EXPECT_DOUBLE_EQ(s.model.constants.at("k0"), base.model.constants.at("k0"));
  EXPECT_DOUBLE_EQ(s.controller.gains.gamma, 3);  // read from the case
  EXPECT_DOUBLE_EQ(base.controller.gains.gamma, 2);
  // The calibrated k0 against the closed form: D* = 1 for mu = 0.1 needs
  // 1 = int_0^2 k0 a (2 - a) e^{-1.1 a} da.
  double integral = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * (i + 0.5) / n;
    integral += a * (2 - a) * std::exp(-1.1 * a) * 2.0 / n;
  }
  EXPECT_NEAR(s.model.constants.at("k0"), 1 / integral, 1e-6);
  // Blocks not declared known are read, and their errors name their fields.
  known.reference = false;
  EXPECT_EQ(testing::error_field_of([&] { parse_scenario(json, ".", known); }), "reference.type");
  known.models = false;
  EXPECT_EQ(testing::error_field_of([&] { parse_scenario(json, ".", known); }), "model");
  // Unknown keys are still rejected with known blocks.
  json["controllr"] = 1;
  known.models = known.reference = true;
  EXPECT_EQ(testing::error_field_of([&] { parse_scenario(json, ".", known); }), "controllr");
}

TEST(ScenarioJson, BadInputNamesTheField) {
  Json j = base_scenario();
  j["simulation"]["horizon"] = 0;
  EXPECT_EQ(scenario_error_field(j), "simulation.horizon");
  j = base_scenario();
  j["simulation"]["output_step"] = 10;
  EXPECT_EQ(scenario_error_field(j), "simulation.output_step");
  j = base_scenario();
  j["simulation"]["plant"] = "spectral";
  EXPECT_EQ(scenario_error_field(j), "simulation.plant");
  j = base_scenario();
  j["reference"] = {{"type", "sawtooth"}};
  EXPECT_EQ(scenario_error_field(j), "reference.type");
  j = base_scenario();
  j["controller"]["gamma"] = -2;
  EXPECT_EQ(scenario_error_field(j), "controller.gamma");
  j = base_scenario();
  j["controller"]["observer_gains"] = {4, -8};
  EXPECT_EQ(scenario_error_field(j), "controller.observer_gains[1]");
  j = base_scenario();
  j["reference"] = {{"type", "constant"}, {"value", -1}};
  EXPECT_EQ(scenario_error_field(j), "reference.value");
  j = base_scenario();
  j["reference"] = {{"type", "ramp"}, {"offset", 0.3}, {"slope", 0.75}, {"slop", 1}};
  EXPECT_EQ(scenario_error_field(j), "reference.slop");
  j = base_scenario();
  j["simulaton"] = j["simulation"];
  EXPECT_EQ(scenario_error_field(j), "simulaton");
}

TEST(ScenarioJson, VerificationEnforcesValidityAndA3) {
  Json j = base_scenario();
  j["reference"] = {{"type", "ramp"}, {"offset", 0.3}, {"slope", 0.75}};
  Scenario s = parse_scenario(j, ".");
  EXPECT_THROW(verify_tracking(s), InputError);
  s.allow_invalid_reference = true;
  VerificationResult r = verify_tracking(s);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("not in the class"), std::string::npos);
  Json out = verification_to_json(r, s);
  EXPECT_NEAR(out["validity"]["t_crit"].get<double>(), 1.6, 1e-9);
  EXPECT_EQ(out["series"]["t"].size(), out["series"]["y"].size());
  EXPECT_TRUE(out["certificate"].is_null());
  // The printed x0 of the paper violates A3 (docs/equations.md, item 2).
  j = base_scenario();
  j["initial_profile"] = "-0.054*a + exp(-1.30*a)";
  EXPECT_THROW(verify_tracking(parse_scenario(j, ".")), InputError);
}

}  // namespace
}  // namespace yieldtrack::io
