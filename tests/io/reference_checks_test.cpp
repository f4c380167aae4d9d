// The reference formats check what the class Y needs: a formula's derivative
// against its y (closed form d/dt (2 + 0.1 sin t) = 0.1 cos t), its declared
// tail against y, and a reference file's degree (C1 needs degree >= 2).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/model/input_error.h"
#include <yieldtrack/io/reference_json.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack::io {
namespace {

std::string reference_error_field(const Json& json) {
  return testing::error_field_of([&] { parse_reference(json, ".", "reference"); });
}

Json formula(const std::string& extra) {
  return parse_json_text(R"j({"type": "formula", "y": "2 + 0.1*sin(t)", "tail": "periodic",
                             "tail_time": 6.283185307179586)j" +
                             extra + "}",
                         "reference");
}

TEST(ReferenceChecks, FormulaDerivativeMayBeOmitted) {
  const ReferencePtr r = parse_reference(formula(""), ".", "reference");
  for (double t : {0.0, 1.0, 2.5, 7.0}) EXPECT_NEAR(r->derivative(t), 0.1 * std::cos(t), 1e-11);
}

TEST(ReferenceChecks, AWrongDerivativeNamesItsField) {
  EXPECT_EQ(reference_error_field(formula(R"j(, "derivative": "0")j")), "reference.derivative");
  EXPECT_EQ(reference_error_field(formula(R"j(, "derivative": "0.1*cos(t)")j")), "no error");
}

TEST(ReferenceChecks, AWrongPeriodNamesTheTailTime) {
  const Json json = parse_json_text(
      R"j({"type": "formula", "y": "2 + 0.1*sin(t)", "tail": "periodic", "tail_time": 6})j",
      "reference");
  EXPECT_EQ(reference_error_field(json), "reference.tail_time");
}

TEST(ReferenceChecks, DegreeOneFileIsRejected) {
  const Json json = parse_json_text(R"({"type": "bspline_log", "degree": 1,
      "knots": [0, 0, 1, 2, 3, 4, 4], "coefficients": [0, 0.1, 0.2, 0.2, 0.2],
      "domain": [0, 4], "periodic": false})",
                                    "reference");
  try {
    parse_bspline_log_reference(json, "reference");
    ADD_FAILURE() << "degree 1 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "reference.degree");
    EXPECT_NE(e.rule().find("C1"), std::string::npos) << e.rule();
  }
}

}  // namespace
}  // namespace yieldtrack::io
