// validate(PlanOptions): Ipopt's settings outside what it can run with are refused
// with the field named; plan_reference refuses them before solving.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/planner/planner.h>

namespace yieldtrack {
namespace {

std::string field_of(const PlanOptions& o) {
  try {
    validate(o);
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

TEST(PlanOptions, EachRuleNamesItsField) {
  EXPECT_EQ(field_of(PlanOptions{}), "");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double tol : {0.0, -1e-9, 1e-300, 1.0, nan, HUGE_VAL}) {
    PlanOptions o;
    o.tolerance = tol;
    EXPECT_EQ(field_of(o), "tolerance") << tol;
  }
  PlanOptions o;
  o.tolerance = 1e-14;
  EXPECT_EQ(field_of(o), "");
  for (int n : {0, -1, 100001}) {
    PlanOptions m;
    m.max_iterations = n;
    EXPECT_EQ(field_of(m), "max_iterations") << n;
  }
  PlanOptions p;
  p.print_level = 13;
  EXPECT_EQ(field_of(p), "print_level");
  PlanOptions d;
  d.derivative_test = "third-order";
  EXPECT_EQ(field_of(d), "derivative_test");
}

TEST(PlanOptions, PlanReferenceRefusesThemBeforeSolving) {
  PlanRequest request;  // the default request; only the options are wrong
  PlanOptions o;
  o.max_iterations = 0;
  try {
    plan_reference(request, 1.0, 0.5, 1.5, o);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "max_iterations");
  }
}

}  // namespace
}  // namespace yieldtrack
