// Reference JSON: write then read round trip, and the knot convention checked
// against an independent de Boor evaluation written here (scipy's algorithm,
// including extrapolate='periodic').
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tests/model/input_error.h"
#include <yieldtrack/io/reference_json.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {
namespace {

// scipy.interpolate.BSpline(t, c, k, extrapolate) at x: de Boor's triangular scheme.
double scipy_bspline(const std::vector<double>& t, const std::vector<double>& c, int k, double x,
                     bool periodic) {
  const int n = static_cast<int>(c.size());
  if (periodic) x = t[k] + std::fmod(x - t[k], t[n] - t[k]);
  int l = k;
  while (l < n - 1 && x >= t[l + 1]) ++l;  // t_l <= x < t_{l+1} (last span at the right end)
  std::vector<double> d(c.begin() + (l - k), c.begin() + (l + 1));
  for (int r = 1; r <= k; ++r)
    for (int j = k; j >= r; --j) {
      const int i = j + l - k;
      const double alpha = (x - t[i]) / (t[i + k + 1 - r] - t[i]);
      d[j] = (1 - alpha) * d[j - 1] + alpha * d[j];
    }
  return d[k];
}

PlannedReference periodic_plan() {
  PlanRequest r;
  r.kind = PlanKind::kPeriodic;
  r.objective = PlanObjectiveType::kHarvest;
  r.horizon = 2.0, r.knots = 8, r.y_min = 1.0, r.y_max = 3.0;
  r.weight = AgeFunction::formula("1+0.8*sin(pi*t)", {}, "w", "t");
  return plan_reference(r, 1.0, 0.5, 1.5);
}

PlannedReference transition_plan() {
  PlanRequest r;
  r.kind = PlanKind::kTransition;
  r.objective = PlanObjectiveType::kMargin;
  r.from = 1.0, r.to = 3.0, r.horizon = 5.0, r.knots = 6, r.degree = 5;
  return plan_reference(r, 1.0, 0.5, 1.5);
}

class ReferenceJson : public ::testing::TestWithParam<bool> {};

TEST_P(ReferenceJson, KnotConventionMatchesIndependentDeBoorAndRoundTrips) {
  const bool periodic = GetParam();
  const PlannedReference planned = periodic ? periodic_plan() : transition_plan();
  ASSERT_TRUE(planned.summary.ok) << planned.summary.full_report();
  const io::Json json = io::reference_to_json(planned, 11);
  EXPECT_EQ(json.at("type"), "bspline_log");
  EXPECT_EQ(json.at("periodic"), periodic);
  EXPECT_EQ(json.at("after_domain"), periodic ? "repeat" : "hold");
  const auto knots = json.at("knots").get<std::vector<double>>();
  const auto coefficients = json.at("coefficients").get<std::vector<double>>();
  const int k = json.at("degree");
  const double T = json.at("domain")[1];
  EXPECT_EQ(knots.size(), coefficients.size() + k + 1);
  const auto& ref = *planned.reference;
  for (double t = 0.0; t <= 3 * T; t += 0.0173) {
    const double x = periodic ? t : std::min(t, T);  // "hold" after the domain
    EXPECT_NEAR(std::exp(scipy_bspline(knots, coefficients, k, x, periodic)), ref.value(t), 1e-12)
        << t;
  }
  // Samples are the reference itself.
  const auto& samples = json.at("samples");
  for (int i = 0; i < 11; ++i) {
    const double t = samples.at("t")[i];
    EXPECT_NEAR(samples.at("y")[i].get<double>(), ref.value(t), 1e-14);
    EXPECT_NEAR(samples.at("ydot")[i].get<double>(), ref.derivative(t), 1e-14);
    EXPECT_NEAR(samples.at("dilution")[i].get<double>(), 1.0 - ref.log_derivative(t), 1e-14);
  }
  EXPECT_EQ(json.at("report").at("ipopt").at("status"), planned.summary.status);
  EXPECT_EQ(json.at("report").at("sup_ratio"), planned.summary.sup_ratio);

  // Write, read back: the same function, and the same exact v' range.
  const auto file = std::filesystem::temp_directory_path() /
                    (std::string("yieldtrack_ref_") + (periodic ? "p" : "t") + ".json");
  io::write_reference_file(file, planned);
  const ReferencePtr back = io::load_reference_file(file);
  std::filesystem::remove(file);
  EXPECT_EQ(back->type(), "bspline_log");
  EXPECT_EQ(back->tail().kind, ref.tail().kind);
  EXPECT_NEAR(back->tail().time, T, 1e-15);
  for (double t = 0.0; t <= 3 * T; t += 0.0311) {
    EXPECT_NEAR(back->value(t), ref.value(t), 1e-13);
    EXPECT_NEAR(back->derivative(t), ref.derivative(t), 1e-12);
  }
  EXPECT_NEAR(back->exact_log_derivative_range()->second, planned.summary.sup_ratio, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(PeriodicAndClamped, ReferenceJson, ::testing::Bool());

std::string bspline_error_field(const io::Json& json) {
  return testing::error_field_of([&] { io::parse_bspline_reference(json, "reference"); });
}

TEST(ReferenceJsonErrors, NameTheField) {
  const io::Json good = io::reference_to_json(periodic_plan());
  EXPECT_EQ(bspline_error_field(good), "no error");
  io::Json bad = good;
  bad["type"] = "spline";
  EXPECT_EQ(bspline_error_field(bad), "reference.type");
  bad = good, bad["coefficients"].erase(0);
  EXPECT_EQ(bspline_error_field(bad), "reference.coefficients");
  bad = good, bad["coefficients"][8] = 7.0;  // must repeat coefficients[0]
  EXPECT_EQ(bspline_error_field(bad), "reference.coefficients[8]");
  bad = good, bad["after_domain"] = "hold";
  EXPECT_EQ(bspline_error_field(bad), "reference.after_domain");
  bad = good, bad["knots"][3] = 0.1234;
  EXPECT_EQ(bspline_error_field(bad), "reference.knots");
  bad = good, bad["colour"] = "blue";
  EXPECT_EQ(bspline_error_field(bad), "reference.colour");
  bad = good, bad["domain"] = {1.0, 2.0};
  EXPECT_EQ(bspline_error_field(bad), "reference.domain");
}

TEST(ReferenceJsonErrors, UnusablePlanIsNeverWritten) {
  PlanRequest r;
  r.kind = PlanKind::kTransition;
  r.objective = PlanObjectiveType::kMargin;
  r.from = 1.0, r.to = 3.0, r.horizon = 1.0, r.knots = 8, r.margin = 0.05;
  const PlannedReference planned = plan_reference(r, 1.0, 0.5, 1.5);
  ASSERT_FALSE(planned.summary.ok);
  const auto file = std::filesystem::temp_directory_path() / "yieldtrack_never.json";
  std::filesystem::remove(file);
  EXPECT_THROW(io::write_reference_file(file, planned), InputError);
  EXPECT_FALSE(std::filesystem::exists(file));
}

}  // namespace
}  // namespace yieldtrack
