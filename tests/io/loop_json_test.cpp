// The loop keys of the scenario format (open loop, sensor, pump, production)
// and the result's production and loop blocks.
#include <gtest/gtest.h>

#include <string>

#include <yieldtrack/io/result_json.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack::io {
namespace {

Json scenario(const std::string& extra) {
  return parse_json_text(R"json({
    "model": "examples/paper/model.json",
    "initial_profile": {"equilibrium": 2},
    "reference": {"type": "constant", "value": 2},
    "simulation": {"plant": "characteristics", "horizon": 4, "output_step": 0.01})json" +
                             extra + "}",
                         "scenario");
}

void expect_field(const std::string& extra, const std::string& field) {
  try {
    parse_scenario(scenario(extra), YIELDTRACK_SOURCE_DIR);
    ADD_FAILURE() << "no error for " << extra;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << extra;
  }
}

TEST(LoopJson, OpenLoopScheduleRunsFromTheScenario) {
  // D = 1.2 constant from y = 2 x*: y = 2 e^{-(1.2 - D*) t}, D* = 1; below y_min = 1.8
  // from t = ln(2/1.8)/0.2 on; harvest int 1.2 y dt in closed form.
  Scenario s = parse_scenario(scenario(R"(, "controller": {"type": "open_loop", "dilution": "1.2"},
      "production": {"bounds": {"y_min": 1.8}})"),
                              YIELDTRACK_SOURCE_DIR);
  ASSERT_TRUE(s.controller.is_open_loop());
  VerificationResult r = verify_tracking(s);
  EXPECT_NEAR(r.run.y.back(), 2 * std::exp(-0.2 * 4), 1e-8);
  EXPECT_NEAR(r.production.harvest, 1.2 * 2 / 0.2 * (1 - std::exp(-0.8)), 1e-8);
  ASSERT_TRUE(r.production.capacity_violations.has_value());
  ASSERT_EQ(r.production.capacity_violations->size(), 1u);
  EXPECT_NEAR(r.production.capacity_violations->front().first, std::log(2 / 1.8) / 0.2, 1e-5);
  Json out = verification_to_json(r, s);
  EXPECT_EQ(out["loop"]["controller"]["type"], "open_loop");
  EXPECT_TRUE(out["production"]["revenue"].is_null());
  EXPECT_EQ(out["production"]["capacity_violations"].size(), 1u);
}

TEST(LoopJson, SensorAndPumpKeys) {
  Scenario s = parse_scenario(
      scenario(R"(, "measurement": {"noise": {"relative_sd": 0.02, "seed": 3}, "delay": 0.1,
          "sample_period": 0.05}, "actuator": {"slew": 0.5})"),
      YIELDTRACK_SOURCE_DIR);
  EXPECT_DOUBLE_EQ(s.controller.sample_period, 0.05);
  EXPECT_EQ(s.simulation.measurement.seed, 3u);
  EXPECT_DOUBLE_EQ(s.simulation.measurement.delay, 0.1);
  EXPECT_DOUBLE_EQ(s.simulation.actuator.slew, 0.5);
}

TEST(LoopJson, BadLoopKeysNameTheirField) {
  expect_field(R"(, "measurement": {"noise": {"relative_sd": 0.02}})", "measurement.noise");
  expect_field(R"(, "measurement": {"delay": -1})", "measurement.delay");
  expect_field(R"(, "actuator": {"slew": 0})", "actuator.slew");
  expect_field(R"(, "controller": {"type": "pid"})", "controller.type");
  expect_field(R"(, "controller": {"type": "open_loop", "dilution": {"t": [0, 1], "D": [1]}})",
               "controller.dilution.D");
  expect_field(R"(, "controller": {"sample_period": 0.1}, "measurement": {"sample_period": 0.05})",
               "measurement.sample_period");
}

}  // namespace
}  // namespace yieldtrack::io
