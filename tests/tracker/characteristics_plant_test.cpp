// The exact plant: designed order, conservation of Pi, initial output, and
// first-order convergence of the upwind baseline towards it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/tracker/paper_example.h"
#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/quadrature.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/upwind_plant.h>

namespace yieldtrack {
namespace {

struct Fixture {
  AgeModel model = testing::paper_model();
  Equilibrium eq = Equilibrium::compute(model);
  AgeFunction x0 = testing::perturbed_profile(eq);
};

double max_relative_difference(const FactoredPlant& a, const FactoredPlant& b, double horizon) {
  double worst = 0;
  for (int i = 0; i <= 1000; ++i) {
    double t = horizon * i / 1000;
    worst = std::max(worst, std::abs(a.free_output(t) / b.free_output(t) - 1));
  }
  return worst;
}

TEST(CharacteristicsPlant, ConvergesAtDesignedOrder) {
  Fixture f;
  const double horizon = 10;
  CharacteristicsPlant reference(f.eq, f.x0, horizon, {64, 7, 8});
  std::vector<double> errors;
  for (double steps : {4.0, 8.0, 16.0}) {
    CharacteristicsPlant plant(f.eq, f.x0, horizon, {steps, 7, 8});
    errors.push_back(max_relative_difference(plant, reference, horizon));
    std::printf("steps/age %5.0f  max rel error in h %.3e\n", steps, errors.back());
  }
  // Designed order p + 1 = 8: halving dt divides the error by 2^8 = 256;
  // accept an observed order above 7 (ratio > 128).
  EXPECT_GT(errors[0] / errors[1], 128.0);
  EXPECT_GT(errors[1] / errors[2], 128.0);
  EXPECT_LT(errors[2], 1e-8);  // the default grid meets the accuracy target
}

TEST(CharacteristicsPlant, ProjectedProfileWithKinkKeepsTheOrder) {
  // make_compatible adds a C^3 bump ending at eps = 0.5: psi and h lose
  // smoothness at t = j A - eps, which the grid hits and the stencils respect.
  Fixture f;
  AgeFunction x0 =
      make_compatible(f.eq, AgeFunction::formula("1.25*exp(-1.1*a)*(1+0.3*cos(3*a))", {}, "x0"));
  ASSERT_FALSE(x0.breakpoints().empty());
  CharacteristicsPlant reference(f.eq, x0, 6, {96, 7, 8});
  std::vector<double> errors;
  for (double steps : {8.0, 16.0, 32.0}) {
    CharacteristicsPlant plant(f.eq, x0, 6, {steps, 7, 8});
    errors.push_back(max_relative_difference(plant, reference, 6));
    std::printf("projected x0: steps/age %3.0f  max rel error in h %.3e\n", steps, errors.back());
  }
  EXPECT_GT(errors[0] / errors[1], 128.0);
  EXPECT_GT(errors[1] / errors[2], 128.0);
  EXPECT_LT(errors[2], 1e-8);  // the default grid (32 steps per unit age)
}

TEST(CharacteristicsPlant, InitialOutputAndConservation) {
  Fixture f;
  CharacteristicsPlant plant(f.eq, f.x0, 30);
  // h(0) = <p, x0> (p = 1): integrate x0 independently.
  QuadratureRule rule = gauss_legendre_rule(0, 2, 8, 20);
  double mass = 0;
  for (Eigen::Index i = 0; i < rule.nodes.size(); ++i)
    mass += rule.weights(i) * f.x0(rule.nodes(i));
  EXPECT_NEAR(plant.free_output(0), mass, 1e-12 * mass);
  // psi -> 0 as t grows (Pi is conserved, the other modes decay): h -> Pi(x0).
  EXPECT_NEAR(plant.free_output(30), plant.initial_projection(), 1e-9);
  EXPECT_GT(std::abs(plant.free_output(1.0) / plant.initial_projection() - 1), 1e-3);
  // <pi, x* psi(t - .)> = 0 for every t (Pi(x[t]) = Pi(x0) exp(int (D* - D))).
  for (double t : {0.5, 1.7, 3.3, 8.0}) {
    rule = testing::age_rule_at(t);
    double weighted = 0, norm = 0;
    for (Eigen::Index i = 0; i < rule.nodes.size(); ++i) {
      double a = rule.nodes(i), w = rule.weights(i) * f.eq.adjoint(a) * f.eq.profile(a);
      weighted += w * plant.psi(t - a);
      norm += w;
    }
    EXPECT_NEAR(weighted / norm, 0.0, 1e-9) << "t = " << t;
  }
  // psi is continuous at t = 0 under A3.
  EXPECT_NEAR(plant.psi(-1e-12), plant.psi(0), 1e-9);
}

TEST(UpwindPlant, ConvergesAtFirstOrderToTheExactPlant) {
  Fixture f;
  const double horizon = 6, dilution = 1.1;
  CharacteristicsPlant exact(f.eq, f.x0, horizon);
  std::vector<double> errors;
  for (int cells : {100, 200, 400, 800}) {
    UpwindPlant plant(f.model, f.x0, {cells, 1.0});
    double dt = plant.max_time_step(), worst = 0;
    int steps = static_cast<int>(std::lround(horizon / dt));
    for (int n = 1; n <= steps; ++n) {
      plant.step(dt, dilution);
      double t = n * dt;
      double truth = std::exp(-(dilution - f.eq.dilution()) * t) * exact.free_output(t);
      worst = std::max(worst, std::abs(plant.output() / truth - 1));
    }
    errors.push_back(worst);
    std::printf("cells %4d  max rel error in y %.3e\n", cells, worst);
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    double order = std::log2(errors[i - 1] / errors[i]);
    EXPECT_GT(order, 0.8);
    EXPECT_LT(order, 1.3);
  }
}

}  // namespace
}  // namespace yieldtrack
