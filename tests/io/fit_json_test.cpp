// FIT.json: the example reads, data given as a file, inline or as a list with
// profiles of their own; the rules of the estimates name their fields; the
// fitted model is the model JSON with the estimates in its constants.
#include <gtest/gtest.h>

#include "tests/io/examples_dir.h"
#include "tests/model/input_error.h"
#include <yieldtrack/io/fit_json.h>

namespace yieldtrack::io {
namespace {

Json fit_json() {
  return parse_json_text(R"json({
    "model": "model.json", "initial_profile": "c * exp(-3*a)", "data": "run1.csv",
    "estimate": {"k0": {"initial": 5, "bounds": [1, 20]}, "c": {"initial": 1, "bounds": [0.1, 10]}}})json",
                         "fit");
}

const std::filesystem::path kFit = testing::kExamples / "fit";

TEST(FitJson, ReadsTheExample) {
  const FitDocument doc = load_fit_file(kFit / "fit.json");
  ASSERT_EQ(doc.spec.experiments.size(), 1u);
  EXPECT_EQ(doc.spec.experiments[0].log.source, "run1.csv");
  EXPECT_EQ(doc.spec.experiments[0].log.size(), 51u);
  EXPECT_EQ(doc.spec.estimate.size(), 3u);
  EXPECT_EQ(doc.spec.noise, NoiseModel::kRelative);
  EXPECT_EQ(doc.model["units"]["time"], "h");
}

TEST(FitJson, InlineDataAndAListWithOwnProfiles) {
  Json json = fit_json();
  json["data"] =
      Json::array({Json{{"t", {0, 1, 2}}, {"D", {1, 1, 1}}, {"y", {nullptr, 1.2, 1.3}}},
                   Json{{"path", "run1.csv"}, {"initial_profile", {{"formula", "2*c*exp(-a)"}}}}});
  const FitDocument doc = parse_fit(json, kFit);
  ASSERT_EQ(doc.spec.experiments.size(), 2u);
  EXPECT_EQ(doc.spec.experiments[0].log.path, "data[0]");
  EXPECT_TRUE(std::isnan(doc.spec.experiments[0].log.y[0]));
  EXPECT_EQ(doc.spec.experiments[0].initial_profile.function->formula, "c * exp(-3*a)");
  EXPECT_EQ(doc.spec.experiments[1].initial_profile.function->formula, "2*c*exp(-a)");
  EXPECT_EQ(doc.spec.experiments[1].initial_profile.field, "data[1].initial_profile");
}

TEST(FitJson, RulesOfTheEstimatesNameTheirFields) {
  auto field_of = [](Json json) {
    return testing::input_error([&] { parse_fit(json, kFit); }).field();
  };
  Json json = fit_json();
  json["estimate"]["k0"]["initial"] = 25;
  EXPECT_EQ(field_of(json), "estimate.k0.initial");
  json = fit_json();
  json["estimate"]["q"] = {{"initial", 1}, {"bounds", {0, 2}}};
  EXPECT_EQ(field_of(json), "estimate.q");  // used nowhere
  json = fit_json();
  json["model"] =
      parse_json_text(R"json({"age_max": 2, "mortality": "0.1", "birth_kernel": "k0*a*(2-a)",
      "output_weight": "1", "constants": {"k0": 2}, "dilution_bounds": [0.5, 1.5],
      "calibrate": {"constant": "k0", "equilibrium_dilution": 1}})json",
                      "model");
  EXPECT_EQ(field_of(json), "estimate.k0");  // calibrated
  json = fit_json();
  json["estimate"]["c"]["bounds"] = {2, 1};
  EXPECT_EQ(field_of(json), "estimate.c.bounds");
  json = fit_json();
  json.erase("initial_profile");
  EXPECT_EQ(field_of(json), "data.initial_profile");
  json = fit_json();
  json["noise"] = "gaussian";
  EXPECT_EQ(field_of(json), "noise");
}

TEST(FitJson, FittedModelHasTheEstimatesInItsConstants) {
  const FitDocument doc = load_fit_file(kFit / "fit.json");
  FitResult result;
  result.fitted_constants = {{"k0", 2.25}, {"m1", 0.31}};
  const Json model = fitted_model_json(doc.model, result);
  EXPECT_EQ(model["constants"]["k0"], 2.25);
  EXPECT_EQ(model["constants"]["m1"], 0.31);
  EXPECT_EQ(model["mortality"], doc.model["mortality"]);
  EXPECT_EQ(model["units"], doc.model["units"]);
}

}  // namespace
}  // namespace yieldtrack::io
