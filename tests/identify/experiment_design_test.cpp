// design-experiment for the age-dependent model (k0 = 2.2, m1 = 0.3, c = 1),
// 11 samples on [0, 10], 1 % relative noise:
//  - the Fisher information of the chosen and of equally spaced times,
//    recomputed from the independent solver's output (central differences),
//    agrees with the library's, and the D-optimal times have the larger
//    log det F;
//  - the predicted standard errors agree with the spread of 20 refits of data
//    made by the independent solver at the chosen times within 30 %;
//  - the plan holds t = 0 and the sampling times at least min_spacing apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/identify/fit_data.h"
#include <yieldtrack/identify/experiment_design.h>
#include <yieldtrack/identify/fit.h>

namespace yieldtrack {
namespace {

using testing::estimated;

constexpr int kStepsPerAge = 100;  // the solver's h = 0.02
const double kStep = 2.0 / kStepsPerAge;
const Eigen::Vector3d kDesignTruth(2.2, 0.3, 1.0);  // k0, m1, c

DesignSpec design_spec() {
  DesignSpec d;
  d.model = testing::age_dependent_model();
  d.model.constants = {{"m0", 0.1}, {"k0", 2.2}, {"m1", 0.3}};
  d.initial_profile.function = testing::formula_spec("c*exp(-3*a)", "initial_profile");
  d.estimate = {estimated("k0", 2.2, 1, 10), estimated("m1", 0.3, 0, 1),
                estimated("c", 1, 0.1, 10)};
  d.duration = 10;
  d.samples = 11;
  d.noise_level = 0.01;
  d.dilution = 1.0;
  return d;
}

std::vector<double> solver_output(const Eigen::Vector3d& theta) {
  return testing::renewal_free_output(
      testing::age_dependent_renewal(theta[0], 0.1, theta[1], theta[2]), 10, kStepsPerAge);
}

std::size_t grid_index(double t) {
  const double k = t / kStep;
  EXPECT_NEAR(k, std::round(k), 1e-9) << "t = " << t << " is not on the solver's grid";
  return static_cast<std::size_t>(std::lround(k));
}

// log det of sum_i J_i^T J_i / sigma^2, J_i = d ln y(t_i)/d theta from the solver.
double independent_log_det(const std::vector<double>& times, Eigen::Vector3d* errors = nullptr) {
  Eigen::MatrixXd j(times.size(), 3);
  for (int p = 0; p < 3; ++p) {
    Eigen::Vector3d up = kDesignTruth, down = kDesignTruth;
    const double h = 1e-4 * kDesignTruth[p];
    up[p] += h;
    down[p] -= h;
    const std::vector<double> yu = solver_output(up), yd = solver_output(down);
    for (std::size_t i = 0; i < times.size(); ++i) {
      const std::size_t k = grid_index(times[i]);
      j(i, p) = (std::log(yu[k]) - std::log(yd[k])) / (2 * h);
    }
  }
  const Eigen::MatrixXd f = j.transpose() * j / (0.01 * 0.01);
  if (errors) *errors = f.inverse().diagonal().cwiseSqrt();
  return std::log(f.determinant());
}

TEST(ExperimentDesign, InformationAgreesWithTheIndependentSolverAndBeatsEqualSpacing) {
  const DesignResult r = design_experiment(design_spec());
  ASSERT_EQ(r.times.size(), 11u);
  Eigen::Vector3d errors;
  const double optimal = independent_log_det(r.times, &errors);
  const double equal = independent_log_det(r.equal_times);
  EXPECT_NEAR(r.log_det, optimal, 1e-3);
  EXPECT_NEAR(r.equal_log_det, equal, 1e-3);
  EXPECT_GT(optimal, equal + 0.5);  // a clearly smaller confidence volume
  for (int p = 0; p < 3; ++p) EXPECT_NEAR(r.standard_errors[p] / errors[p], 1.0, 1e-3);
  const double spacing = 10.0 / 22;  // the default T / (2 N)
  for (std::size_t i = 1; i < r.times.size(); ++i)
    EXPECT_GE(r.times[i] - r.times[i - 1], spacing - 1e-9);
  EXPECT_EQ(r.plan.t.front(), 0.0);
  EXPECT_EQ(std::count(r.measure.begin(), r.measure.end(), true), 11);
}

TEST(ExperimentDesign, PredictedErrorsAgreeWithTheSpreadOfRefits) {
  const DesignResult r = design_experiment(design_spec());
  const std::vector<double> u = solver_output(kDesignTruth);
  const int seeds = 20;
  std::vector<Eigen::Vector3d> estimates;
  for (int seed = 0; seed < seeds; ++seed) {
    ReactorLog log = r.plan;
    log.source = "plan";
    std::vector<double> free(log.size());
    for (std::size_t i = 0; i < log.size(); ++i) free[i] = u[grid_index(log.t[i])];
    testing::add_measurements(log, free, 1, 0.01, 500 + seed, 0);
    for (std::size_t i = 0; i < log.size(); ++i)
      if (!r.measure[i]) log.y[i] = NAN;
    FitSpec spec = testing::age_dependent_fit(log);
    spec.model.constants["m0"] = 0.1;
    spec.estimate = {estimated("k0", 2.5, 1, 10), estimated("m1", 0.35, 0, 1),
                     estimated("c", 1.1, 0.1, 10)};
    const FitResult f = fit(spec);
    ASSERT_TRUE(f.converged) << seed;
    estimates.push_back(
        Eigen::Vector3d(f.estimates[0].value, f.estimates[1].value, f.estimates[2].value));
  }
  for (int p = 0; p < 3; ++p) {
    double mean = 0, spread = 0;
    for (const auto& e : estimates) mean += e[p] / seeds;
    for (const auto& e : estimates) spread += std::pow(e[p] - mean, 2) / (seeds - 1);
    EXPECT_NEAR(std::sqrt(spread) / r.standard_errors[p], 1.0, 0.3)
        << "parameter " << p << ": spread " << std::sqrt(spread) << ", predicted "
        << r.standard_errors[p];
  }
}

TEST(ExperimentDesign, RefusesWhatCannotBeDesigned) {
  DesignSpec d = design_spec();
  d.samples = 2;  // fewer than the three names
  EXPECT_THROW(design_experiment(d), InputError);
  d = design_spec();
  d.min_spacing = 2;  // 10 gaps of 2 do not fit into 10
  EXPECT_THROW(design_experiment(d), InputError);
  d = design_spec();
  d.dilution = 3;  // outside the dilution bounds
  EXPECT_THROW(design_experiment(d), InputError);
}

}  // namespace
}  // namespace yieldtrack
