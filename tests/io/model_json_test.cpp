// The model JSON format: the paper's file, tables, strictness and error paths.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/io/examples_dir.h"
#include <yieldtrack/io/model_json.h>
#include <yieldtrack/model/equilibrium.h>

namespace yieldtrack::io {
namespace {

using testing::kExamples;

Json paper_json() {
  return Json::parse(R"json({"age_max": 2, "mortality": "mu", "birth_kernel": "k0*a*(2-a)",
    "output_weight": "1", "constants": {"mu": 0.1, "k0": 2},
    "dilution_bounds": [0.5, 1.5],
    "calibrate": {"constant": "k0", "equilibrium_dilution": 1.0}})json");
}

// Expects an InputError whose field is `field` and whose text contains `text`.
template <class F>
void expect_input_error(F&& f, const std::string& field, const std::string& text) {
  try {
    f();
    FAIL() << "no error for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(ModelJson, PaperExampleFileCalibratesK0) {
  const AgeModel model = load_model_file(kExamples / "paper" / "model.json");
  EXPECT_EQ(model.age_max, 2.0);
  EXPECT_NEAR(model.constants.at("k0"), 2.00038, 2.00038 * 1e-5);
  ASSERT_TRUE(model.calibration.has_value());
  EXPECT_EQ(model.calibration->constant, "k0");
  EXPECT_NEAR(Equilibrium::compute(model).dilution(), 1.0, 1e-12);
}

TEST(ModelJson, TableVariantAgreesWithFormula) {
  const AgeModel table = load_model_file(kExamples / "paper" / "model_table.json");
  EXPECT_TRUE(table.birth_kernel.is_table());
  // 41 nodes of k0 a (2-a): linear interpolation error h^2/8 * max|k''| ~ 1e-3.
  EXPECT_NEAR(Equilibrium::compute(table).dilution(), 1.0, 2e-3);
}

TEST(ModelJson, FunctionSpecs) {
  const FunctionSpec formula = parse_function_spec(Json("a*a"), "m.k");
  EXPECT_EQ(formula.formula, "a*a");
  EXPECT_EQ(formula.field, "m.k");
  const FunctionSpec table =
      parse_function_spec(Json::parse(R"({"a": [0, 1], "value": [2, 3]})"), "m.k");
  EXPECT_EQ(table.table_a.size(), 2u);
  EXPECT_EQ(table.table_value[1], 3.0);
  expect_input_error(
      [] { parse_function_spec(Json::parse(R"({"a": [0, 1], "values": [2, 3]})"), "m.k"); },
      "m.k.values", "unknown key values; did you mean value?");
  expect_input_error([] { parse_function_spec(Json::parse("[1, 2]"), "m.k"); }, "m.k", "formula");
}

TEST(ModelJson, UnknownKeyIsAnError) {
  Json json = paper_json();
  json["mortallity"] = "0.1";
  expect_input_error([&] { parse_model_spec(json, "model"); }, "model.mortallity", "unknown key");
  json = paper_json();
  json["calibrate"]["target"] = 1;
  expect_input_error([&] { parse_model_spec(json, ""); }, "calibrate.target", "unknown key");
}

TEST(ModelJson, BadValuesNameTheirPath) {
  Json json = paper_json();
  json["dilution_bounds"] = {0.5};
  expect_input_error([&] { parse_model_spec(json, "plant_model"); }, "plant_model.dilution_bounds",
                     "[D_min, D_max]");
  json = paper_json();
  json["constants"]["mu"] = "x";
  expect_input_error([&] { parse_model_spec(json, ""); }, "constants.mu", "number");
  json = paper_json();
  json["birth_kernel"] = "k0*a*(2-a";
  expect_input_error([&] { build_model(parse_model_spec(json, "model")); }, "model.birth_kernel",
                     "col 10: expected ')'");
  json = paper_json();
  json["birth_kernel"] = "k1*a*(2-a)";
  expect_input_error([&] { build_model(parse_model_spec(json, "model")); }, "model.birth_kernel",
                     "'k1'");
  json = paper_json();
  json["age_max"] = -2;
  expect_input_error([&] { build_model(parse_model_spec(json, "model")); }, "model.age_max", "> 0");
  json = paper_json();
  json["calibrate"]["constant"] = "k7";
  expect_input_error([&] { build_model(parse_model_spec(json, "model")); },
                     "model.calibrate.constant", "constants");
}

TEST(ModelJson, MalformedFileGivesLineAndColumn) {
  const auto file = std::filesystem::temp_directory_path() / "yieldtrack_model_json_test_bad.json";
  {
    std::ofstream out(file);
    out << "{\n  \"age_max\": 2,\n  \"mortality\": \"mu\" \"birth_kernel\": \"a\"\n}\n";
  }
  try {
    load_model_file(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("column"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
  EXPECT_THROW(load_model_file(kExamples / "paper" / "no_such_model.json"), InputError);
}

TEST(ModelJson, LoadModelFromPathOrInlineObjectWithPrefix) {
  const AgeModel from_path = load_model(Json("paper/model.json"), kExamples, "plant_model");
  const AgeModel inline_model = load_model(paper_json(), kExamples, "plant_model");
  EXPECT_DOUBLE_EQ(from_path.constants.at("k0"), inline_model.constants.at("k0"));
  expect_input_error([] { load_model(Json("paper/missing.json"), kExamples, "plant_model"); },
                     "plant_model", "missing.json");
  Json bad = paper_json();
  bad["extra"] = 1;
  expect_input_error([&] { load_model(bad, kExamples, "plant_model"); }, "plant_model.extra",
                     "unknown key");
  expect_input_error([] { load_model(Json(3), kExamples, "plant_model"); }, "plant_model",
                     "model file");
}

}  // namespace
}  // namespace yieldtrack::io
