// The model's units: read from the model JSON (both optional), carried in the
// built model (calibrated or not), used for labels, written into the result
// JSON; a plant model naming other units is an error.
#include <gtest/gtest.h>

#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/units.h>

namespace yieldtrack::io {
namespace {

Json model_json(const std::string& units, bool calibrate) {
  return Json::parse(R"j({"age_max": 2, "mortality": "mu", "birth_kernel": "k0*a*(2-a)",
    "output_weight": "1", "constants": {"mu": 0.1, "k0": 2}, "dilution_bounds": [0.5, 1.5])j" +
                     std::string(calibrate ? R"(, "calibrate": {"constant": "k0",
    "equilibrium_dilution": 1.0})"
                                           : "") +
                     (units.empty() ? "" : ", \"units\": " + units) + "}");
}

std::string error_of(const Json& json) {
  try {
    build_model(parse_model_spec(json, "model"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ModelUnits, ReadIntoTheBuiltModelWithOrWithoutCalibration) {
  for (bool calibrate : {false, true}) {
    const AgeModel m =
        build_model(parse_model_spec(model_json(R"({"time": "h", "biomass": "g/L"})", calibrate)));
    EXPECT_EQ(m.units.time, "h");
    EXPECT_EQ(m.units.biomass, "g/L");
  }
  const AgeModel only_time = build_model(parse_model_spec(model_json(R"({"time": "d"})", false)));
  EXPECT_EQ(only_time.units.biomass, "");
  EXPECT_EQ(units_to_json(only_time.units), Json::parse(R"({"time": "d", "biomass": null})"));
}

TEST(ModelUnits, BadUnitsNameTheField) {
  EXPECT_NE(error_of(model_json(R"({"time": ""})", false)).find("model.units.time = \"\""),
            std::string::npos);
  EXPECT_NE(error_of(model_json(R"({"time": 3})", false)).find("model.units.time"),
            std::string::npos);
  EXPECT_NE(error_of(model_json(R"({"mass": "g"})", false)).find("model.units.mass"),
            std::string::npos);
}

TEST(ModelUnits, LabelsCarryTheUnits) {
  const ModelUnits u{"h", "g/L"};
  EXPECT_EQ(time_label(u), "t [h]");
  EXPECT_EQ(biomass_label("y", u), "y [g/L]");
  EXPECT_EQ(rate_label("D", u), "D [1/h]");
  EXPECT_EQ(flow_unit(u), "g/L/h");
  EXPECT_EQ(rate_label("D", ModelUnits{"h min", ""}), "D [1/(h min)]");
  EXPECT_EQ(rate_label("D", ModelUnits{}), "D");
  EXPECT_EQ(flow_unit(ModelUnits{"h", ""}), "");
}

TEST(ModelUnits, APlantModelWithOtherUnitsIsRefused) {
  Json scenario = Json::parse(R"({"initial_profile": {"equilibrium": 1},
    "reference": {"type": "constant", "value": 1},
    "simulation": {"horizon": 1, "output_step": 0.1}})");
  scenario["model"] = model_json(R"({"time": "h"})", true);
  scenario["plant_model"] = model_json(R"({"time": "min"})", true);
  try {
    parse_scenario(scenario, ".");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "plant_model.units.time") << e.what();
  }
  scenario["plant_model"] = model_json("", true);  // no units: the planning model's
  EXPECT_EQ(parse_scenario(scenario, ".").model.units.time, "h");
}

}  // namespace
}  // namespace yieldtrack::io
