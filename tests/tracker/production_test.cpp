// Production integrals against an independent quadrature of the output series,
// and capacity violations against a closed-form crossing time.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/tracker/paper_example.h"
#include <yieldtrack/model/references.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/production.h>

namespace yieldtrack {
namespace {

using testing::kBounds;

// Composite Simpson on an even number of equal steps.
template <class F>
double simpson(const std::vector<double>& t, F&& f) {
  double sum = 0;
  for (std::size_t i = 0; i + 2 < t.size(); i += 2)
    sum += (t[i + 2] - t[i]) / 6 * (f(i) + 4 * f(i + 1) + f(i + 2));
  return sum;
}

TEST(Production, IntegralsAgreeWithSimpsonOnTheSeries) {
  AgeModel model = testing::paper_model();
  Equilibrium eq = Equilibrium::compute(model);
  PaperPeriodicReference ref(1.0, 0.05, 1.0);
  CharacteristicsPlant plant(eq, testing::perturbed_profile(eq, 0.1), 10);
  ClosedLoopOptions options{10, 0.0025, 1e-11};
  AgeFunction price = AgeFunction::formula("1 + 0.5*sin(t)", {}, "price", "t");
  AgeFunction demand = AgeFunction::formula("1 + 0.2*cos(t)", {}, "demand", "t");
  options.production.weight = price;
  options.production.demand = demand;
  ControllerOptions c;
  c.observer_initial = {0, 1.0};  // D stays inside the bounds: a smooth integrand
  ClosedLoopResult run = simulate_closed_loop(plant, ref, c, kBounds, options);
  ASSERT_EQ(run.t.size() % 2, 1u);
  auto rate = [&](std::size_t i) { return run.dilution[i] * run.y[i]; };
  double harvest = simpson(run.t, rate);
  double revenue = simpson(run.t, [&](std::size_t i) { return price(run.t[i]) * rate(i); });
  double misfit =
      simpson(run.t, [&](std::size_t i) { return std::pow(rate(i) - demand(run.t[i]), 2); });
  for (std::size_t i = 0; i < run.t.size(); ++i) {
    ASSERT_GT(run.dilution[i], kBounds.min) << run.t[i];
    ASSERT_LT(run.dilution[i], kBounds.max) << run.t[i];
  }
  std::printf("harvest %.12f (Simpson %.12f), revenue %.12f, misfit %.12f\n", run.harvest, harvest,
              *run.revenue, *run.demand_misfit);
  EXPECT_NEAR(run.harvest / harvest, 1.0, 1e-8);
  EXPECT_NEAR(*run.revenue / revenue, 1.0, 1e-8);
  EXPECT_NEAR(*run.demand_misfit / misfit, 1.0, 1e-6);
  EXPECT_GT(run.harvest, 5.0);  // about D y T = 10
}

TEST(Production, NoPriceOrDemandMeansNoRevenueOrMisfit) {
  Equilibrium eq = Equilibrium::compute(testing::paper_model());
  ConstantReference ref(1.0);
  CharacteristicsPlant plant(eq, testing::perturbed_profile(eq), 2);
  ClosedLoopResult run =
      simulate_closed_loop(plant, ref, ControllerOptions{}, kBounds, {2, 0.01, 1e-10});
  EXPECT_FALSE(run.revenue.has_value());
  EXPECT_FALSE(run.demand_misfit.has_value());
}

TEST(Production, CapacityViolationStartsAtTheClosedFormCrossing) {
  // y = 2 e^{-0.05 t}: below y_min = 1.5 from t = ln(2/(1.5 (1 - tol)))/0.05 on;
  // above y_max = 1.9 until t = ln(2/(1.9 (1 + tol)))/0.05, tol = 1e-6 the
  // relative accuracy below which an excursion is not a violation.
  const double tol = 1e-6;
  std::vector<double> t, y;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(0.01 * i);
    y.push_back(2 * std::exp(-0.05 * t.back()));
  }
  auto v = capacity_violations(t, y, 1.5, 1.9);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_DOUBLE_EQ(v[0].first, 0.0);
  EXPECT_NEAR(v[0].second, std::log(2 / (1.9 * (1 + tol))) / 0.05,
              1e-6);  // linear interpolation: dt^2 r / 8
  EXPECT_NEAR(v[1].first, std::log(2 / (1.5 * (1 - tol))) / 0.05,
              1e-6);  // linear interpolation: dt^2 r / 8
  EXPECT_DOUBLE_EQ(v[1].second, 10.0);
  EXPECT_TRUE(capacity_violations(t, y, 0.5, 3.0).empty());
}

TEST(Production, ExcursionWithinThePlantAccuracyIsNoViolation) {
  // a plan that touches y_max = 3, tracked to 3e-9 (the exact plant's accuracy)
  std::vector<double> t{0, 1, 2, 3}, y{2.9, 3 * (1 + 3e-9), 3 * (1 + 2e-9), 2.95};
  EXPECT_TRUE(capacity_violations(t, y, 1.0, 3.0).empty());
  y[2] = 3 * (1 + 1e-4);  // a real overshoot
  EXPECT_EQ(capacity_violations(t, y, 1.0, 3.0).size(), 1u);
}

}  // namespace
}  // namespace yieldtrack
