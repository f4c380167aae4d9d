// Seeded starts: a profile x0 = 1 + 0.8 sin(w a) makes the output depend on w
// through a wave, with local minima of the sum of squares. From w = 5 alone
// the search stops in one; with seeded starts the fit returns the best
// minimum (w near the truth 3, within 3 standard errors), reports that the
// initial values led elsewhere, and keeps every search in `starts`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/identify/fit_data.h"
#include <yieldtrack/identify/fit.h>

namespace yieldtrack {
namespace {

FitSpec wave_fit(double initial, int starts) {
  testing::RenewalModel truth = testing::age_dependent_renewal(3.0, 0.1, 0.5, 1.0);
  truth.initial_profile = [](double a) { return 1 + 0.8 * std::sin(3 * a); };
  static const std::vector<double> u = testing::renewal_free_output(truth, 4, 50);
  ReactorLog log = testing::pump_log(4, 0.08);
  testing::add_measurements(log, u, 2, 0.01, 9);
  FitSpec spec = testing::age_dependent_fit(log);
  spec.experiments[0].initial_profile.function =
      testing::formula_spec("1 + 0.8*sin(w*a)", "initial_profile");
  spec.estimate = {testing::estimated("w", initial, 0.5, 12)};
  spec.options.starts = starts;
  return spec;
}

TEST(MultiStart, ALocalMinimumIsReportedNotReturned) {
  const FitResult alone = fit(wave_fit(5, 1));
  const FitResult seeded = fit(wave_fit(5, 8));
  const ParameterEstimate& w = seeded.estimates[0];
  EXPECT_LT(std::abs(w.value - 3), 3 * w.standard_error) << w.value << " +- " << w.standard_error;
  EXPECT_GT(std::abs(alone.estimates[0].value - 3), 1.0) << "no local minimum from w = 5";
  EXPECT_GT(alone.residual_sd, 2 * seeded.residual_sd);
  ASSERT_EQ(seeded.starts.size(), 8u);
  EXPECT_EQ(seeded.starts[0].initial[0], 5.0);
  EXPECT_NEAR(seeded.starts[0].estimate[0], alone.estimates[0].value, 1e-6);
  EXPECT_NE(seeded.best_start, 0);
  EXPECT_TRUE(std::any_of(seeded.warnings.begin(), seeded.warnings.end(), [](const std::string& s) {
    return s.find("the search from the initial values ended at a higher sum of squares") !=
           std::string::npos;
  }));
}

}  // namespace
}  // namespace yieldtrack
