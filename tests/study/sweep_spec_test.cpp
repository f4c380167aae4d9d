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
