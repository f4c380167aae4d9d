// fit against data made by an independent solver (tests/identify/fit_data.h):
// age-dependent mortality, 1 % relative noise, 20 seeds: every estimate within
// 3 standard errors of the truth, the 95 % intervals cover the truth in at
// least 17 of 20, the reported standard errors agree with the spread of the
// estimates over the seeds within 30 %. With profiles: the profile intervals
// lie close to the Wald intervals (the model is nearly linear at 1 % noise)
// and the seeded starts end where the initial values do.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/identify/fit_data.h"
#include <yieldtrack/identify/fit.h>

namespace yieldtrack {
namespace {

const double kSeedTruth[] = {3.0, 0.5, 1.0};  // k0, m1, c

TEST(Fit, TwentySeedsOfAgeDependentMortality) {
  const int seeds = 20;
  std::vector<std::vector<double>> estimates(3), errors(3);
  std::vector<int> covered(3, 0);
  for (int seed = 0; seed < seeds; ++seed) {
    const FitResult r = fit(testing::age_dependent_fit(testing::age_dependent_log(1000 + seed)));
    ASSERT_TRUE(r.converged) << seed;
    ASSERT_EQ(r.samples, 50);
    for (int j = 0; j < 3; ++j) {
      const ParameterEstimate& e = r.estimates[j];
      EXPECT_LT(std::abs(e.value - kSeedTruth[j]), 3 * e.standard_error)
          << e.name << " seed " << seed << ": " << e.value << " +- " << e.standard_error;
      covered[j] += e.interval_low <= kSeedTruth[j] && kSeedTruth[j] <= e.interval_high;
      estimates[j].push_back(e.value);
      errors[j].push_back(e.standard_error);
    }
  }
  for (int j = 0; j < 3; ++j) {
    double mean = 0, se = 0, spread = 0;
    for (int s = 0; s < seeds; ++s) mean += estimates[j][s] / seeds, se += errors[j][s] / seeds;
    for (int s = 0; s < seeds; ++s) spread += std::pow(estimates[j][s] - mean, 2) / (seeds - 1);
    spread = std::sqrt(spread);
    EXPECT_GE(covered[j], 17) << "parameter " << j;
    EXPECT_NEAR(spread / se, 1.0, 0.3)
        << "parameter " << j << ": spread " << spread << ", reported " << se;
  }
}

// One estimate entering as ln c: Delta(c) = n (ln c - ln c_hat)^2 / s^2 exactly,
// so the profile interval is c_hat exp(+- t s / sqrt(n)).
TEST(Fit, ProfileIntervalOfALogLinearEstimateIsExact) {
  FitSpec spec = testing::age_dependent_fit(testing::age_dependent_log(5));
  spec.estimate = {testing::estimated("c", 2, 0.1, 10)};
  spec.options.profiles = true;
  const FitResult r = fit(spec);
  const ParameterEstimate& c = r.estimates[0];
  ASSERT_TRUE(c.profile_low && c.profile_high);
  const double half = r.t_quantile * r.residual_sd / std::sqrt(r.samples);
  EXPECT_NEAR(*c.profile_low / c.value, std::exp(-half), 1e-4 * half);
  EXPECT_NEAR(*c.profile_high / c.value, std::exp(half), 1e-4 * half);
  EXPECT_NEAR(c.standard_error, c.value * r.residual_sd / std::sqrt(r.samples), 1e-6 * c.value);
}

// The ends of the profile intervals, checked by separate fits with the
// constant fixed there: Delta = (S - S_min) / s^2 is the threshold t^2.
TEST(Fit, ProfileEndsAreWhereTheThresholdIs) {
  const ReactorLog log = testing::age_dependent_log(77);
  FitSpec spec = testing::age_dependent_fit(log);
  spec.options.profiles = true;
  spec.options.starts = 3;
  const FitResult r = fit(spec);
  ASSERT_EQ(r.starts.size(), 3u);
  EXPECT_EQ(r.starts[0].initial[0], 5.0);  // the initial values first
  const double minimum = std::pow(r.residual_sd, 2) * (r.samples - 3);
  const double variance = std::pow(r.residual_sd, 2), threshold = std::pow(r.t_quantile, 2);
  for (int j = 0; j < 2; ++j) {  // k0 and m1
    const ParameterEstimate& e = r.estimates[j];
    ASSERT_TRUE(e.profile_low && e.profile_high) << e.name;
    // Nearly linear at 1 % noise: the profile interval is close to the Wald interval.
    EXPECT_NEAR(*e.profile_low, e.interval_low, 0.5 * e.standard_error) << e.name;
    EXPECT_NEAR(*e.profile_high, e.interval_high, 0.5 * e.standard_error) << e.name;
    for (double end : {*e.profile_low, *e.profile_high}) {
      FitSpec fixed = testing::age_dependent_fit(log);
      fixed.model.constants[e.name] = end;
      fixed.estimate.erase(fixed.estimate.begin() + j);
      fixed.estimate[0].initial = r.estimates[j == 0 ? 1 : 0].value;
      fixed.estimate[1].initial = r.estimates[2].value;
      const FitResult f = fit(fixed);
      const double delta = (std::pow(f.residual_sd, 2) * (f.samples - 2) - minimum) / variance;
      EXPECT_NEAR(delta, threshold, 0.03 * threshold) << e.name << " = " << end;
    }
  }
  for (const SearchStart& s : r.starts) {
    if (!s.converged) continue;
    EXPECT_NEAR(s.estimate[0], r.estimates[0].value, 1e-3 * r.estimates[0].standard_error);
  }
}

// Two logs of one culture model, each from its own initial profile (c1 exp(-3 a),
// and 2 exp(-a) c2 at twice the sampling interval): the model's constants are
// shared, each level belongs to its log; the joint fit is within 3 SE of the
// truth and its information on k0 larger than the first log's alone.
TEST(Fit, TwoLogsShareTheModelsConstants) {
  testing::RenewalModel second = testing::age_dependent_renewal(3.0, 0.1, 0.5, 1.0);
  second.initial_profile = [](double a) { return 2 * std::exp(-a); };
  const std::vector<double> u = testing::renewal_free_output(second, 10, 50);
  ReactorLog other = testing::pump_log(10, 0.4);
  other.source = "run2";
  testing::add_measurements(other, u, 10, 0.01, 31);
  FitSpec spec = testing::age_dependent_fit(testing::age_dependent_log(30));
  spec.experiments[0].initial_profile.function =
      testing::formula_spec("c1*exp(-3*a)", "data[0].initial_profile");
  Experiment e;
  e.log = other;
  e.initial_profile.function = testing::formula_spec("2*c2*exp(-a)", "data[1].initial_profile");
  spec.experiments.push_back(e);
  spec.estimate = {testing::estimated("k0", 5, 2, 20), testing::estimated("m1", 0.3, 0, 1.5),
                   testing::estimated("c1", 2, 0.1, 10), testing::estimated("c2", 2, 0.1, 10)};
  const FitResult both = fit(spec);
  ASSERT_EQ(both.samples, 75);
  const double truth[] = {3.0, 0.5, 1.0, 1.0};
  for (int j = 0; j < 4; ++j)
    EXPECT_LT(std::abs(both.estimates[j].value - truth[j]), 3 * both.estimates[j].standard_error)
        << both.estimates[j].name;
  const FitResult one = fit(testing::age_dependent_fit(testing::age_dependent_log(30)));
  // More rows can only add information: SE / s (the part that is not the noise's
  // estimate) shrinks.
  EXPECT_LT(both.estimates[0].standard_error / both.residual_sd,
            one.estimates[0].standard_error / one.residual_sd);
  ASSERT_EQ(both.experiments.size(), 2u);
  EXPECT_EQ(both.experiments[1].source, "run2");
}

// One sample 50 % too high: without a loss it pulls ln c up by ln(1.5)/50;
// a Huber loss of scale 0.03 (3 noise sd) takes most of that pull away.
TEST(Fit, ARobustLossDownweightsAnOutlier) {
  ReactorLog log = testing::age_dependent_log(8);
  log.y[20] *= 1.5;
  FitSpec spec = testing::age_dependent_fit(log);
  spec.estimate = {testing::estimated("c", 2, 0.1, 10)};
  spec.model.constants["k0"] = 3.0;
  const double plain = fit(spec).estimates[0].value;
  spec.options.loss = RobustLoss{"huber", 0.03};
  const double robust = fit(spec).estimates[0].value;
  EXPECT_GT(std::log(plain), std::log(1.5) / 50 * 0.8);  // the outlier's pull
  EXPECT_LT(std::abs(std::log(robust)), std::abs(std::log(plain)) / 3);
}

}  // namespace
}  // namespace yieldtrack
