// What a fit reports that the data can and cannot tell:
//  - a constant mortality with dilution: the notes say it is identified only
//    through D* (dD*/dm = -1), and D* is right within 3 standard errors
//    (D* of the truth by bisection on its own quadrature, not the library's);
//  - a constant that does not enter the data (D* calibrated, equilibrium
//    start, so y = y0 exp(int (D* - D))): both profile bounds are null, the
//    warnings say "not identifiable from these data", its standard error is
//    null and the level y0 is found;
//  - k0 and m1 of the age-dependent model are more than 0.99 correlated and
//    the warning says the data fix their combination through D*.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/identify/fit_data.h"
#include <yieldtrack/identify/fit.h>

namespace yieldtrack {
namespace {

using testing::estimated;
using testing::formula_spec;

bool any_contains(const std::vector<std::string>& lines, const std::string& a,
                  const std::string& b = "") {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) {
    return l.find(a) != std::string::npos && l.find(b) != std::string::npos;
  });
}

// D* of k = k0 a (2 - a), mu = m on [0, 2]: 1 = int k e^{-(D + m) a} da, by
// Simpson's rule (2000 panels) and bisection.
double constant_mortality_dilution(double k0, double m) {
  const auto lotka = [&](double d) {
    const int n = 2000;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
      const double a = 2.0 * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      sum += w * k0 * a * (2 - a) * std::exp(-(d + m) * a);
    }
    return sum * (2.0 / n) / 3 - 1;
  };
  double lo = -5, hi = 10;
  for (int k = 0; k < 100; ++k) (lotka(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

TEST(Identifiability, ConstantMortalityIsIdentifiedOnlyThroughTheEquilibriumDilution) {
  const double k0 = 3, m = 0.3;
  testing::RenewalModel truth = testing::age_dependent_renewal(k0, m, 0, 1);
  const std::vector<double> u = testing::renewal_free_output(truth, 10, 50);
  ReactorLog log = testing::pump_log();
  testing::add_measurements(log, u, 5, 0.01, 11);
  FitSpec spec;
  spec.model = testing::age_dependent_model();
  spec.model.mortality = formula_spec("m", "model.mortality");
  spec.model.constants = {{"m", 0.1}, {"k0", 5}};
  Experiment e;
  e.log = log;
  e.initial_profile.function = formula_spec("exp(-3*a)", "initial_profile");
  spec.experiments.push_back(e);
  spec.estimate = {estimated("m", 0.1, 0, 1), estimated("k0", 5, 1, 20)};
  spec.options.starts = 1;
  spec.options.profiles = false;
  const FitResult r = fit(spec);
  EXPECT_TRUE(any_contains(r.notes, "m is an age-independent part of the mortality",
                           "only through D* (dD*/dm = -1)"));
  EXPECT_FALSE(any_contains(r.notes, "k0 is an age-independent"));
  EXPECT_TRUE(
      any_contains(r.notes, "relative noise", "carries no information about the population"));
  EXPECT_LT(std::abs(r.estimates[0].value - m), 3 * r.estimates[0].standard_error);
  EXPECT_LT(std::abs(r.estimates[1].value - k0), 3 * r.estimates[1].standard_error);
  const double d_star = constant_mortality_dilution(k0, m);
  EXPECT_LT(std::abs(r.equilibrium_dilution - d_star), 3 * r.equilibrium_dilution_se)
      << r.equilibrium_dilution << " +- " << r.equilibrium_dilution_se << " vs " << d_star;
  EXPECT_LT(r.equilibrium_dilution_se, 0.1 * r.estimates[0].standard_error);  // D* is sharper
}

TEST(Identifiability, AConstantOutsideTheDataHasNullProfileBounds) {
  ReactorLog log = testing::pump_log(6, 0.2);
  const std::vector<double> theta = cumulative_dilution(log);
  const double y0 = 2.5;
  std::vector<double> u;  // y0 e^{D* t} with D* = 1 (calibrated), at t = 0.2 i
  for (std::size_t i = 0; i < log.size(); ++i) u.push_back(y0 * std::exp(log.t[i]));
  testing::add_measurements(log, u, 1, 0.01, 3);
  FitSpec spec;
  spec.model = testing::age_dependent_model();
  spec.model.calibrate = Calibration{"k0", 1.0};
  Experiment e;
  e.log = log;
  e.initial_profile.equilibrium_name = "y0";
  spec.experiments.push_back(e);
  spec.estimate = {estimated("m1", 0.4, 0, 1), estimated("y0", 1, 0.1, 10)};
  spec.options.starts = 1;
  const FitResult r = fit(spec);
  const ParameterEstimate& m1 = r.estimates[0];
  EXPECT_TRUE(m1.profiled);
  EXPECT_FALSE(m1.profile_low.has_value());
  EXPECT_FALSE(m1.profile_high.has_value());
  EXPECT_TRUE(std::isnan(m1.standard_error));
  EXPECT_TRUE(any_contains(
      r.warnings, "m1: the profile likelihood stays below the threshold up to the lower bound",
      "not identifiable from these data"));
  EXPECT_TRUE(any_contains(r.warnings, "upper bound 1", "not identifiable from these data"));
  EXPECT_EQ(r.covariance_rank, 1);
  const ParameterEstimate& level = r.estimates[1];
  ASSERT_TRUE(level.profile_low && level.profile_high);
  EXPECT_LT(std::abs(level.value - y0), 3 * level.standard_error);
  EXPECT_NEAR(r.equilibrium_dilution, 1.0, 1e-9);
}

TEST(Identifiability, KernelScaleAndAgeDependentMortalityAreFixedThroughTheEquilibriumDilution) {
  const FitResult r = fit(testing::age_dependent_fit(testing::age_dependent_log(21)));
  EXPECT_GT(std::abs(r.correlation(0, 1)), 0.99);
  EXPECT_TRUE(any_contains(r.warnings, "k0 and m1 are 0.9999", "fix their combination through D*"));
  EXPECT_FALSE(any_contains(r.notes, "age-independent part"));  // m1 multiplies a
}

}  // namespace
}  // namespace yieldtrack
