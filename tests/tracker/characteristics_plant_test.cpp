// The exact plant: designed order against an independent solver (characteristics
// + Volterra equation for the births, time-varying input), conservation of Pi,
// initial output, first-order convergence of the upwind baseline towards it, and
// the closed loop of a kink kernel whose panel is split at the kink.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/tracker/paper_example.h"
#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/quadrature.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/upwind_plant.h>

namespace yieldtrack {
namespace {

struct Fixture {
  AgeModel model = testing::paper_model();
  Equilibrium eq = Equilibrium::compute(model);
  AgeFunction x0 = testing::perturbed_profile(eq);
};

// A model unlike the paper's: age-dependent mortality mu(a) = 0.1 + 0.2 a
// (so S(a) = exp(-0.1 a - 0.1 a^2) in closed form), k = k0 a (2 - a) with k0
// calibrated to D* = 1, output weight p(a) = 1 + 0.5 a.
AgeModel aging_model() {
  ModelSpec spec;
  spec.age_max = 2.0;
  spec.mortality = {"0.1+0.2*a", {}, {}, "mortality"};
  spec.birth_kernel = {"k0*a*(2-a)", {}, {}, "birth_kernel"};
  spec.output_weight = {"1+0.5*a", {}, {}, "output_weight"};
  spec.constants = {{"k0", 2.5}};
  spec.dilution_min = 0.5;
  spec.dilution_max = 1.5;
  spec.calibrate = Calibration{"k0", 1.0};
  return build_model(spec);
}

double survival(double a) { return std::exp(-0.1 * a - 0.1 * a * a); }

// Open-loop input D(t) = 1 + 0.3 sin(1.3 t) and its integral.
double input_integral(double t) { return t + 0.3 / 1.3 * (1 - std::cos(1.3 * t)); }

// An independent solver of (PDE)-(BC)-(OE) for a given input D(t): the method
// of characteristics with a Volterra equation for the births
//   B(t) = int_0^min(t,A) k(a) S(a) E(t - a, t) B(t - a) da
//          + int_t^A k(a) x0(a - t) S(a) / S(a - t) da E(0, t),
// E(s, t) = exp(-int_s^t D), and y(t) = int_0^A p(a) x(a, t) da likewise.
// The convolution integrals use the trapezoid rule on a grid of step dt = A / M
// (kinks of B sit at grid nodes), the x0 integrals Gauss-Legendre split at the
// breakpoints of x0; three grids and two Richardson steps cancel the dt^2 and
// dt^4 terms of the trapezoid's error expansion. It shares nothing with
// CharacteristicsPlant (no factorisation, no delay model, no interpolation).
class VolterraReference {
 public:
  VolterraReference(const AgeModel& model, const AgeFunction& x0, double horizon, int m)
      : horizon_(horizon) {
    std::vector<std::vector<double>> runs;
    for (int level : {m, 2 * m, 4 * m}) runs.push_back(solve(model, x0, level));
    for (std::size_t i = 0; i < runs[0].size(); ++i) {
      double y1 = runs[0][i], y2 = runs[1][2 * i], y4 = runs[2][4 * i];
      double r12 = (4 * y2 - y1) / 3, r24 = (4 * y4 - y2) / 3;
      double extrapolated = (16 * r24 - r12) / 15;
      y_.push_back(extrapolated);
      estimate_ = std::max(estimate_, std::abs(r24 / extrapolated - 1));
    }
    dt_ = model.age_max / m;
  }

  // y at grid nodes of the coarsest level (t = i A / m).
  double output(int i) const { return y_[i]; }
  double time(int i) const { return i * dt_; }
  int size() const { return static_cast<int>(y_.size()); }
  // max relative change of the last Richardson step: the reference's own error bar.
  double error_estimate() const { return estimate_; }

 private:
  std::vector<double> solve(const AgeModel& model, const AgeFunction& x0, int m) const {
    const double age_max = model.age_max, dt = age_max / m;
    const int steps = static_cast<int>(std::lround(horizon_ / dt));
    std::vector<double> ks(m + 1), ps(m + 1), growth(steps + 1), b(steps + 1), y(steps + 1);
    for (int j = 0; j <= m; ++j) {
      ks[j] = model.birth_kernel(j * dt) * survival(j * dt);
      ps[j] = model.output_weight(j * dt) * survival(j * dt);
    }
    for (int n = 0; n <= steps; ++n) growth[n] = std::exp(input_integral(n * dt));
    // With b = B exp(int_0^t D): b_n = dt sum'' ks_j b_{n-j} + (x0 part) (trapezoid).
    for (int n = 0; n <= steps; ++n) {
      int top = std::min(n, m);
      double births = initial_part(model.birth_kernel, x0, n * dt, age_max);
      double output = initial_part(model.output_weight, x0, n * dt, age_max);
      for (int j = 1; j <= top; ++j) {
        double w = j == top ? 0.5 * dt : dt;
        births += w * ks[j] * b[n - j];
        output += w * ps[j] * b[n - j];
      }
      double self = top > 0 ? 0.5 * dt : 0.0;  // weight of the j = 0 term
      b[n] = births / (1 - self * ks[0]);
      output += self * ps[0] * b[n];
      y[n] = output / growth[n];
    }
    return y;
  }

  // int_t^A f(a) x0(a - t) S(a) / S(a - t) da (zero once t >= A).
  static double initial_part(const AgeFunction& f, const AgeFunction& x0, double t,
                             double age_max) {
    if (t >= age_max) return 0.0;
    std::vector<double> breaks;
    for (double e : x0.breakpoints())
      if (e + t > t && e + t < age_max) breaks.push_back(e + t);
    QuadratureRule rule = gauss_legendre_rule(t, age_max, 4, 20, breaks);
    double sum = 0;
    for (Eigen::Index i = 0; i < rule.nodes.size(); ++i) {
      double a = rule.nodes(i);
      sum += rule.weights(i) * f(a) * x0(a - t) * survival(a) / survival(a - t);
    }
    return sum;
  }

  double horizon_, dt_ = 0, estimate_ = 0;
  std::vector<double> y_;
};

// y(t) = exp(-int_0^t (D - D*)) h(t) (y_psieta) for the open-loop input.
double plant_output(const CharacteristicsPlant& plant, double t) {
  return std::exp(-(input_integral(t) - plant.scaling_dilution() * t)) * plant.free_output(t);
}

double max_relative_error(const CharacteristicsPlant& plant, const VolterraReference& truth) {
  double worst = 0;
  for (int i = 0; i < truth.size(); ++i)
    worst = std::max(worst, std::abs(plant_output(plant, truth.time(i)) / truth.output(i) - 1));
  return worst;
}

struct AgingFixture {
  AgeModel model = aging_model();
  Equilibrium eq = Equilibrium::compute(model);
};

TEST(CharacteristicsPlant, ConvergesAtDesignedOrderToAnIndependentSolver) {
  AgingFixture f;
  AgeFunction x0 = testing::perturbed_profile(f.eq);
  const double horizon = 6;
  VolterraReference truth(f.model, x0, horizon, 400);
  std::printf("Volterra reference: error estimate %.3e\n", truth.error_estimate());
  ASSERT_LT(truth.error_estimate(), 1e-10);
  std::vector<double> errors;
  for (double steps : {4.0, 8.0, 16.0, 32.0}) {
    CharacteristicsPlant plant(f.eq, x0, horizon, {steps, 7, 8});
    errors.push_back(max_relative_error(plant, truth));
    std::printf("steps/age %5.0f  max rel error in y %.3e\n", steps, errors.back());
  }
  // Designed order p + 1 = 8: halving dt divides the error by 2^8 = 256;
  // accept an observed order above 7 (ratio > 128).
  EXPECT_GT(errors[0] / errors[1], 128.0);
  EXPECT_GT(errors[1] / errors[2], 128.0);
  EXPECT_GT(errors[2] / errors[3], 128.0);
  EXPECT_LT(errors[3], 1e-8);  // the default grid meets the accuracy target
}

TEST(CharacteristicsPlant, ProjectedProfileWithKinkKeepsTheOrder) {
  // make_compatible adds a C^3 bump ending at eps = 0.5: psi and h lose
  // smoothness at t = j A - eps, which the grid hits and the stencils respect.
  AgingFixture f;
  AgeFunction x0 =
      make_compatible(f.eq, AgeFunction::formula("1.25*exp(-1.1*a)*(1+0.3*cos(3*a))", {}, "x0"));
  ASSERT_FALSE(x0.breakpoints().empty());
  VolterraReference truth(f.model, x0, 6, 400);
  std::printf("Volterra reference (projected x0): error estimate %.3e\n", truth.error_estimate());
  ASSERT_LT(truth.error_estimate(), 1e-10);
  std::vector<double> errors;
  for (double steps : {8.0, 16.0, 32.0}) {
    CharacteristicsPlant plant(f.eq, x0, 6, {steps, 7, 8});
    errors.push_back(max_relative_error(plant, truth));
    std::printf("projected x0: steps/age %3.0f  max rel error in y %.3e\n", steps, errors.back());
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

// The kink kernel k = k0 a (2 - a)(0.2 + |a - 1.37|) (the paper's mu and p,
// k0 calibrated to D* = 1): on the default grid (dt = 1/32) the kink lies
// inside a grid interval (1.37 / dt = 43.84), whose panel is split there.
// The closed loop (gains 2, (4, 8), transition 1 -> 3) then agrees with a run
// on four times the steps to the plant's documented 1e-8; the same kernel as
// a callable that hides its kink does not.
AgeModel kink_model(bool hide_kink) {
  ModelSpec spec;
  spec.age_max = 2.0;
  spec.mortality = {"0.1", {}, {}, "mortality"};
  spec.birth_kernel = {"k0*a*(2-a)*(0.2 + abs(a - 1.37))", {}, {}, "birth_kernel"};
  spec.output_weight = {"1", {}, {}, "output_weight"};
  spec.constants = {{"k0", 2.0}};
  spec.dilution_min = 0.5;
  spec.dilution_max = 1.5;
  spec.calibrate = Calibration{"k0", 1.0};
  AgeModel model = build_model(spec);
  if (hide_kink) {
    const AgeFunction k = model.birth_kernel;
    model.birth_kernel = AgeFunction::callable([k](double a) { return k(a); }, "hidden kink");
  }
  return model;
}

double kink_loop_refinement_error(bool hide_kink) {
  const Equilibrium eq = Equilibrium::compute(kink_model(hide_kink));
  const AgeFunction x0 = testing::perturbed_profile(eq);
  const PolynomialTransitionReference ref(1, 3, 5);
  ControllerOptions controller;
  controller.gains = {2.0, 4.0, 8.0};
  controller.observer_initial = {0.0, 0.5};
  const CharacteristicsPlant coarse(eq, x0, 20), fine(eq, x0, 20, {128.0, 7, 8});
  const ClosedLoopOptions options{20, 0.01, 1e-12};
  const ClosedLoopResult a =
      simulate_closed_loop(coarse, ref, controller, testing::kBounds, options);
  const ClosedLoopResult b = simulate_closed_loop(fine, ref, controller, testing::kBounds, options);
  double worst = 0;
  for (std::size_t i = 0; i < a.y.size(); ++i)
    worst = std::max(worst, std::abs(a.y[i] / b.y[i] - 1));
  return worst;
}

TEST(CharacteristicsPlant, PanelsSplitAtAKinkKeepTheDocumentedAccuracy) {
  const double split = kink_loop_refinement_error(false);
  const double hidden = kink_loop_refinement_error(true);
  std::printf("kink kernel, closed loop vs 4x finer grid: %.2e split, %.2e kink hidden\n", split,
              hidden);
  EXPECT_LT(split, 1e-8);
  EXPECT_GT(hidden, 1e-8);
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
