// The sweep reader rejects every bad input of the format with an InputError
// naming the field: unknown path, wrong type, empty range, bad counts, bad
// distributions, too many cases; and it inlines a model given by file name.
#include <gtest/gtest.h>

#include "tests/study/sweep_fixtures.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/study/sweep_spec.h>

namespace yieldtrack::study {
namespace {

Json sweep(const std::string& vary, const std::string& extra = "") {
  Json json = Json::parse(R"({"vary": )" + vary + extra + "}");
  json["base"] = testing::small_scenario();
  return json;
}

std::string field_of(const Json& json, long limit = kDefaultCaseLimit) {
  try {
    parse_sweep_spec(json, ".", limit);
  } catch (const InputError& e) {
    return e.field();
  }
  return "(accepted)";
}

TEST(SweepSpec, BadInputNamesTheField) {
  EXPECT_EQ(field_of(sweep(R"([{"path": "controller.gamma", "values": ["fast"]}])")),
            "vary[0].values[0]");
  EXPECT_EQ(field_of(sweep(R"([{"path": "controller.gama", "values": [1]}])")), "vary[0]");
  EXPECT_EQ(field_of(sweep(R"([{"path": "controler.gamma", "values": [1]}])")), "vary[0].path");
  EXPECT_EQ(field_of(sweep(R"([{"path": "controller.gamma", "range": [2, 2], "count": 3}])")),
            "vary[0].range");
  EXPECT_EQ(field_of(sweep(R"([{"path": "controller.gamma", "range": [1, 2], "count": -3}])")),
            "vary[0].count");
  EXPECT_EQ(field_of(sweep(R"([{"path": "controller.gamma", "values": []}])")), "vary[0].values");
  EXPECT_EQ(field_of(sweep(R"([{"path": "controller.gamma", "normal": [2, -1]}])",
                           R"(, "design": "monte_carlo", "samples": 10)")),
            "vary[0].normal");
  EXPECT_EQ(field_of(sweep(R"([{"path": "controller.gamma", "uniform": [3, 1]}])",
                           R"(, "design": "monte_carlo", "samples": 10)")),
            "vary[0].uniform");
  EXPECT_EQ(field_of(sweep(R"([{"path": "controller.gamma", "uniform": [1, 3]}])",
                           R"(, "design": "monte_carlo", "samples": -5)")),
            "samples");
  EXPECT_EQ(field_of(sweep(R"([{"path": "controller.gamma", "uniform": [1, 3]}])")), "vary[0]");
  EXPECT_EQ(field_of(sweep(R"([{"path": "controller.gamma", "uniform": [1, 3]}])",
                           R"(, "design": "monte_carlo", "samples": 200)"),
                     100),
            "samples");
  EXPECT_EQ(field_of(sweep(R"([{"path": "controller.gamma", "range": [1, 2], "count": 20},
                               {"path": "reference.duration", "range": [3, 5], "count": 20}])"),
                     100),
            "vary");
  EXPECT_EQ(field_of(sweep(R"([{"path": "controller.gamma", "values": [1]}])",
                           R"(, "design": "grid", "sample": 3)")),
            "sample");
}

TEST(SweepSpec, APathIntoAModelFileInlinesTheModel) {
  const SweepSpec spec =
      parse_sweep_spec(sweep(R"([{"path": "model.constants.mu", "values": [0.1, 0.2]}])"), ".");
  ASSERT_TRUE(spec.base["model"].is_object());
  EXPECT_EQ(spec.base["model"]["constants"]["mu"].get<double>(), 0.1);
  EXPECT_EQ(spec.case_count(), 2);
}

}  // namespace
}  // namespace yieldtrack::study

namespace yieldtrack::study {
namespace {

// The small scenario with an uncertainty box over mu (its model's value 0.1).
Json boxed_sweep(const std::string& vary, const std::string& extra = "") {
  Json json = sweep(vary, extra);
  json["base"]["uncertainty"] = {{"constants", {{"mu", {0.09, 0.11}}}}};
  return json;
}

TEST(SweepSpec, AConstantOfTheBoxCannotBeVaried) {
  const Json json = boxed_sweep(R"([{"path": "controller.gamma", "values": [2]},
                                    {"path": "model.constants.mu", "values": [0.1, 0.105]}])");
  try {
    parse_sweep_spec(json, ".");
    FAIL() << "accepted a varied constant of the box";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "vary[1].path");
    EXPECT_EQ(e.value(), "model.constants.mu");
    EXPECT_NE(e.rule().find("the constant mu of the base's uncertainty box"), std::string::npos)
        << e.rule();
    EXPECT_NE(e.rule().find("uncertainty.constants.mu"), std::string::npos) << e.rule();
  }
  // With a plant model the box is the plant's: the planning model's mu may vary.
  Json planning = boxed_sweep(R"([{"path": "model.constants.mu", "values": [0.1, 0.105]}])");
  planning["base"]["plant_model"] = planning["base"]["model"];
  const SweepSpec spec = parse_sweep_spec(planning, ".");
  EXPECT_TRUE(spec.box);
  planning["vary"][0]["path"] = "plant_model.constants.mu";
  EXPECT_EQ(field_of(planning), "vary[0].path");
  // The box itself may vary (an interval per case).
  EXPECT_EQ(field_of(boxed_sweep(
                R"([{"path": "uncertainty.constants.mu", "values": [[0.09, 0.11], [0.1, 0.1]]}])")),
            "(accepted)");
}

TEST(SweepSpec, TheBoxSampleIsReadForABoxOnly) {
  const std::string gamma = R"([{"path": "controller.gamma", "values": [2]}])";
  const SweepSpec spec =
      parse_sweep_spec(boxed_sweep(gamma, R"(, "box_sample": {"samples": 3, "seed": 9})"), ".");
  EXPECT_TRUE(spec.box);
  EXPECT_EQ(spec.box_sample.samples, 3);
  EXPECT_EQ(spec.box_sample.seed, 9u);
  EXPECT_EQ(parse_sweep_spec(boxed_sweep(gamma), ".").box_sample.samples, 16);
  EXPECT_FALSE(parse_sweep_spec(sweep(gamma), ".").box);
  EXPECT_EQ(field_of(sweep(gamma, R"(, "box_sample": {"samples": 3})")), "box_sample");
  EXPECT_EQ(field_of(boxed_sweep(gamma, R"(, "box_sample": {"samples": 2.5})")),
            "box_sample.samples");
  EXPECT_EQ(field_of(boxed_sweep(gamma, R"(, "box_sample": {"seed": -1})")), "box_sample.seed");
  EXPECT_NE(field_of(boxed_sweep(gamma, R"(, "box_sample": {"sample": 3})")), "(accepted)");
}

}  // namespace
}  // namespace yieldtrack::study
