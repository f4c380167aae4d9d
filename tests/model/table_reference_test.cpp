// The table fit (table_fit) against a known smooth yield: the residual converges
// at the cubic rate as the samples get denser, the exact validity range of the
// fit matches the closed-form sup/inf of y'/y, and the smoothing penalty has
// its closed-form limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/table_reference.h>
#include <yieldtrack/model/validity.h>

namespace yieldtrack {
namespace {

// y = 2 + tanh((t - 5)/2): a start-up from about 1 to about 3, sampled on
// [0, 20] where it has settled (v'(20) ~ 1e-7: the fit's v'(T) = 0 costs nothing).
constexpr double kEnd = 20.0;
double y_true(double t) { return 2.0 + std::tanh((t - 5.0) / 2.0); }
double log_derivative_true(double t) {
  const double th = std::tanh((t - 5.0) / 2.0);
  return 0.5 * (1.0 - th * th) / (2.0 + th);
}

// sup of y'/y by golden-section search around the densest sample (closed form only).
double sup_log_derivative_true() {
  double best = 0.0, at = 0.0;
  for (int i = 0; i <= 10000; ++i) {
    const double t = kEnd * i / 10000;
    if (log_derivative_true(t) > best) best = log_derivative_true(t), at = t;
  }
  double a = at - 0.01, b = at + 0.01;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int k = 0; k < 100; ++k) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (log_derivative_true(c) > log_derivative_true(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  return log_derivative_true(0.5 * (a + b));
}

struct Samples {
  std::vector<double> t, y;
};

Samples sampled(double spacing) {
  Samples s;
  const int n = static_cast<int>(std::lround(kEnd / spacing));
  for (int i = 0; i <= n; ++i) {
    s.t.push_back(kEnd * i / n);
    s.y.push_back(y_true(s.t.back()));
  }
  return s;
}

// max |ln y_fit - ln y| on a fine grid (between the samples too).
double max_log_error(const TableReference& fit) {
  double worst = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    const double t = kEnd * i / 4000;
    worst = std::max(worst, std::abs(fit.log_value(t) - std::log(y_true(t))));
  }
  return worst;
}

TEST(TableReference, ResidualConvergesAtTheCubicRateAsTheSamplesGetDenser) {
  std::vector<double> residual, error;
  for (double h : {0.4, 0.2, 0.1}) {
    const auto fit = fit_table_reference(sampled(h).t, sampled(h).y);
    EXPECT_EQ(fit->fit().intervals, default_table_intervals(fit->fit().points));
    residual.push_back(fit->fit().max_abs_log_residual);
    error.push_back(max_log_error(*fit));
    EXPECT_LE(fit->fit().rms_log_residual, fit->fit().max_abs_log_residual);
  }
  for (std::size_t k = 1; k < residual.size(); ++k) {
    // knot spacing ~ 4h halves: a cubic least-squares fit gains ~2^4
    EXPECT_GT(residual[k - 1] / residual[k], 10.0) << k;
    EXPECT_GT(error[k - 1] / error[k], 10.0) << k;
  }
  EXPECT_LT(error.back(), 1e-5);
}

TEST(TableReference, ExactValidityRangeMatchesTheClosedFormWithinTheFitError) {
  const double sup = sup_log_derivative_true();
  double previous = INFINITY;
  for (double h : {0.4, 0.2, 0.1}) {
    const auto fit = fit_table_reference(sampled(h).t, sampled(h).y);
    const ValidityReport v = check_validity(*fit, 1.0, 0.5, 1.5);
    EXPECT_TRUE(v.exhaustive);  // the exact B-spline range, not samples
    EXPECT_TRUE(v.in_class);
    // v' of the fit is within O(knot spacing^3) of the true log-derivative
    double derivative_error = 0.0;
    for (int i = 0; i <= 4000; ++i) {
      const double t = kEnd * i / 4000;
      derivative_error =
          std::max(derivative_error, std::abs(fit->log_derivative(t) - log_derivative_true(t)));
    }
    EXPECT_LE(std::abs(v.sup_ratio - sup), derivative_error + 1e-12) << h;
    EXPECT_GT(previous / derivative_error, 5.0) << h;  // ~2^3 per halving
    previous = derivative_error;
    std::printf("h = %g: |sup fit - sup| = %.3g, max |v' fit - v'| = %.3g\n", h,
                std::abs(v.sup_ratio - sup), derivative_error);
    // inf: y is increasing, the fit's v' is >= 0 up to the fit error, and the hold after T is 0
    EXPECT_LE(v.inf_ratio, 0.0);
    EXPECT_GT(v.inf_ratio, -derivative_error - 1e-12);
  }
  EXPECT_LT(previous, 1e-4);
}

TEST(TableReference, HeldAfterTheLastSampleWithAContinuousDerivative) {
  const Samples s = sampled(0.1);
  const auto fit = fit_table_reference(s.t, s.y);
  EXPECT_NEAR(fit->log_derivative(kEnd - 1e-9), 0.0, 1e-7);  // v'(T) = 0 by construction
  EXPECT_EQ(fit->log_derivative(kEnd + 0.5), 0.0);
  EXPECT_NEAR(fit->value(kEnd + 2), fit->value(kEnd), 1e-15);
  EXPECT_EQ(fit->type(), "table");
}

TEST(TableReference, LargeSmoothingTendsToTheMeanOfLnY) {
  // lambda -> infinity forces v'' = 0, and v'(T) = 0 then leaves v constant:
  // the least-squares constant, the mean of ln y_i.
  const Samples s = sampled(0.5);
  double mean = 0.0;
  for (double y : s.y) mean += std::log(y) / s.y.size();
  const auto fit = fit_table_reference(s.t, s.y, {std::nullopt, 1e8});
  for (double t : {0.0, 3.3, kEnd}) EXPECT_NEAR(fit->log_value(t), mean, 1e-5);
  // a moderate smoothing lies between interpolation and the constant
  const auto rough = fit_table_reference(s.t, s.y);
  const auto smooth = fit_table_reference(s.t, s.y, {std::nullopt, 1.0});
  EXPECT_GT(smooth->fit().rms_log_residual, rough->fit().rms_log_residual);
  EXPECT_LT(smooth->fit().rms_log_residual, fit->fit().rms_log_residual);
}

void expect_input_error(const std::vector<double>& t, const std::vector<double>& y,
                        const TableFitOptions& options, const std::string& field) {
  try {
    fit_table_reference(t, y, options);
    ADD_FAILURE() << "no error for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

TEST(TableReference, BadTablesNameTheSampleAndColumn) {
  expect_input_error({0, 1, 1, 2, 3}, {1, 1, 1, 1, 1}, {}, "t[2]");
  expect_input_error({0, 1, 2, 3, 4}, {1, 1, -1, 1, 1}, {}, "y[2]");
  expect_input_error({0.5, 1, 2, 3, 4}, {1, 1, 1, 1, 1}, {}, "t[0]");
  expect_input_error({0, 1, 2}, {1, 1, 1}, {}, "t[3]");
  expect_input_error({0, 1, 2, 3, 4}, {1, 1, 1, 1, 1}, {3, 0.0}, "t[5]");  // 3 spans need 6
  expect_input_error({0, 1, 2, 3, 4}, {1, 1, 1, 1, 1}, {std::nullopt, -1.0}, "smoothing");
  // 20 spans over samples clustered at both ends: spans without data
  std::vector<double> t{0, 0.1, 0.2, 0.3, 9.7, 9.8, 9.9, 10}, y(8, 2.0);
  for (int i = 0; i < 20; ++i) t.insert(t.begin() + 4 + i, 0.3 + 1e-3 * (i + 1)), y.push_back(2);
  expect_input_error(t, y, {20, 0.0}, "knots");
  EXPECT_NO_THROW(fit_table_reference(t, y, {20, 1e-3}));  // the penalty determines them
  EXPECT_EQ(find_table_defect({0, 1, 2, 3}, {1, 2, 3, 4}, 4), std::nullopt);
}

}  // namespace
}  // namespace yieldtrack
