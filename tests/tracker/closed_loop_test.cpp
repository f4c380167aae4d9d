// Closed loop of the controller with the exact plant: integrator accuracy,
// the delay-model identities, convergence (z2 -> D*, ln(y/y_ref) -> 0), a
// wrong planning model, saturation, sampled data and the upwind baseline.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/tracker/paper_example.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/quadrature.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>

namespace yieldtrack {
namespace {

using testing::kBounds;

ControllerOptions paper_controller() {
  ControllerOptions c;
  c.gains = {2.0, 4.0, 8.0};
  c.observer_initial = {0.0, 0.5};
  return c;
}

using Loop = testing::PaperLoop;

double max_relative(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] / b[i] - 1));
  return worst;
}

// From x0 = y0 x* the free output is h = y0 for all t, so the loop reduces to
// the ODE  (ln y)' = D* - D,  z' = (z_dot),  D = sat(D_FF + z2 + gamma e),
// integrated here independently by classical RK4 with a fixed small step.
struct Rk4Truth {
  std::vector<double> t, y;
};
Rk4Truth equilibrium_start_rk4(const YieldReference& ref, double y0, double dstar, double horizon,
                               double every, int substeps) {
  ControllerGains g = paper_controller().gains;
  auto rhs = [&](double t, const Eigen::Vector3d& w) {  // ln y, z1, z2
    double e = w(0) - std::log(ref.value(t)), ff = -ref.log_derivative(t);
    double d = std::clamp(ff + w(2) + g.gamma * e, kBounds.min, kBounds.max);
    return Eigen::Vector3d(dstar - d, -g.l1 * w(1) + w(2) + g.l1 * e + ff - d,
                           -g.l2 * w(1) + g.l2 * e);
  };
  Rk4Truth out;
  Eigen::Vector3d w(std::log(y0), 0.0, 0.5);
  double h = every / substeps;
  long outputs = std::lround(horizon / every);
  for (long i = 0; i <= outputs; ++i) {
    out.t.push_back(i * every);
    out.y.push_back(std::exp(w(0)));
    for (int k = 0; k < substeps; ++k) {
      double t = i * every + k * h;
      Eigen::Vector3d k1 = rhs(t, w), k2 = rhs(t + h / 2, w + h / 2 * k1),
                      k3 = rhs(t + h / 2, w + h / 2 * k2), k4 = rhs(t + h, w + h * k3);
      w += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  return out;
}

TEST(ClosedLoop, DenseOutputAgreesWithAnIndependentIntegrator) {
  Loop l;
  PolynomialTransitionReference ref(1, 3, 5);
  AgeFunction x0 = AgeFunction::callable([&](double a) { return 0.8 * l.eq.profile(a); }, "0.8 x*");
  CharacteristicsPlant plant(l.eq, x0, 20);
  ClosedLoopResult run =
      simulate_closed_loop(plant, ref, paper_controller(), kBounds, {20, 0.01, 1e-11});
  Rk4Truth truth = equilibrium_start_rk4(ref, 0.8, l.eq.dilution(), 20, 0.01, 40);
  ASSERT_EQ(run.t.size(), truth.t.size());
  double error = max_relative(run.y, truth.y);
  std::printf("closed loop from 0.8 x*: max rel error in y vs RK4 %.2e (%ld steps, %ld rejected)\n",
              error, run.steps, run.rejected_steps);
  EXPECT_LT(error, 1e-8);
  // The steps follow the error control, not the 2,000 output times.
  EXPECT_LT(run.steps, 800);
}

TEST(ClosedLoop, StepsDoNotDependOnTheOutputGrid) {
  Loop l;
  PolynomialTransitionReference ref(1, 3, 5);
  CharacteristicsPlant plant(l.eq, l.x0, 20);
  ClosedLoopResult coarse =
      simulate_closed_loop(plant, ref, paper_controller(), kBounds, {20, 0.5, 1e-11});
  ClosedLoopResult fine =
      simulate_closed_loop(plant, ref, paper_controller(), kBounds, {20, 0.002, 1e-11});
  EXPECT_EQ(coarse.steps, fine.steps);
  ASSERT_EQ(coarse.t.size(), 41u);
  for (std::size_t i = 0; i < coarse.t.size(); ++i) {
    EXPECT_NEAR(coarse.y[i] / fine.y[250 * i], 1.0, 1e-14) << coarse.t[i];
  }
}

TEST(ClosedLoop, DelayModelIdentities) {
  Loop l;
  PolynomialTransitionReference ref(1, 3, 5);
  CharacteristicsPlant plant(l.eq, l.x0, 12);
  ClosedLoopResult run =
      simulate_closed_loop(plant, ref, paper_controller(), kBounds, {12, 0.005, 1e-11});
  double pi0 = plant.initial_projection();
  // eta from (ODE_eta) integrated independently (Simpson on the output grid).
  double eta = std::log(pi0 / ref.value(0));
  auto eta_rate = [&](std::size_t i) {
    return l.eq.dilution() - ref.log_derivative(run.t[i]) - run.dilution[i];
  };
  for (std::size_t i = 0; i + 2 < run.t.size(); i += 2) {
    double h = run.t[i + 2] - run.t[i];
    eta += h / 6 * (eta_rate(i) + 4 * eta_rate(i + 1) + eta_rate(i + 2));
    std::size_t k = i + 2;
    if (k % 20 != 0) continue;
    double t = run.t[k];
    // delta from psi by quadrature (def_delta); x(a,t) from (x_psieta).
    double conv = 0, output = 0, weighted = 0, norm = 0;
    QuadratureRule rule = testing::age_rule_at(t);
    double scale = pi0 * std::exp(l.eq.dilution() * t - run.theta[k]);
    for (Eigen::Index j = 0; j < rule.nodes.size(); ++j) {
      double a = rule.nodes(j), w = rule.weights(j);
      double x = l.eq.profile(a) * scale * (1 + plant.psi(t - a));
      conv += w * l.eq.output_kernel(a) * plant.psi(t - a);
      output += w * x;  // p = 1
      weighted += w * l.eq.adjoint(a) * x;
      norm += w * l.eq.adjoint(a) * l.eq.profile(a);
    }
    // eta in closed form from theta = int D, and from (ODE_eta) by Simpson.
    double eta_exact = std::log(pi0 / ref.value(t)) + l.eq.dilution() * t - run.theta[k];
    EXPECT_NEAR(eta, eta_exact, 1e-5) << "t = " << t;
    EXPECT_NEAR(eta_exact + std::log(1 + conv), run.log_error[k], 5e-9)
        << "t = " << t;                                              // (Y_psidelta)
    EXPECT_NEAR(output / run.y[k], 1.0, 5e-9) << "t = " << t;        // (y_psieta)
    EXPECT_NEAR(weighted / norm / scale, 1.0, 1e-9) << "t = " << t;  // Pi(x[t])
  }
}

TEST(ClosedLoop, ValidReferencesAreTrackedAndTheObserverFindsDStar) {
  Loop l;
  PolynomialTransitionReference transition(1, 3, 5);
  PaperPeriodicReference periodic(1.0, 0.05, std::numbers::pi / 3);
  for (const YieldReference* ref : {static_cast<const YieldReference*>(&transition),
                                    static_cast<const YieldReference*>(&periodic)}) {
    CharacteristicsPlant plant(l.eq, l.x0, 30);
    ClosedLoopResult run =
        simulate_closed_loop(plant, *ref, paper_controller(), kBounds, {30, 0.01, 1e-10});
    EXPECT_GT(std::abs(run.log_error.front()), 0.1) << ref->type();
    EXPECT_LT(std::abs(run.log_error.back()), 1e-4) << ref->type();
    EXPECT_NEAR(run.z2.back(), l.eq.dilution(), 1e-3) << ref->type();
  }
}

TEST(ClosedLoop, PlantModelDifferentFromThePlanningModelStillConverges) {
  // The controller knows only [D_min, D_max]; the plant has mortality 0.15.
  AgeModel plant_model = testing::paper_model(0.15, false);
  Equilibrium plant_eq = Equilibrium::compute(plant_model);
  ASSERT_LT(plant_eq.dilution(), 0.99);
  CharacteristicsPlant plant(plant_eq, testing::perturbed_profile(plant_eq), 40);
  PolynomialTransitionReference ref(1, 3, 5);
  ClosedLoopResult run =
      simulate_closed_loop(plant, ref, paper_controller(), kBounds, {40, 0.01, 1e-10});
  EXPECT_LT(std::abs(run.log_error.back()), 1e-4);
  EXPECT_NEAR(run.z2.back(), plant_eq.dilution(), 1e-3);
}

TEST(ClosedLoop, RampSaturatesAtDMinThenTracks) {
  Loop l;
  RampReference ramp(0.3, 0.75);
  AgeFunction x0 = AgeFunction::callable([&](double a) { return 0.3 * l.eq.profile(a); }, "x*");
  CharacteristicsPlant plant(l.eq, x0, 20);
  ClosedLoopResult run =
      simulate_closed_loop(plant, ramp, paper_controller(), kBounds, {20, 0.01, 1e-10});
  // Early on the reference grows faster than e^{(D* - D_min) t}: D sits at D_min,
  // and then y grows exactly like y(0) e^{(D* - D_min) t} (paper, section 6).
  std::size_t at_half = 50;
  EXPECT_DOUBLE_EQ(run.dilution[at_half], 0.5);
  EXPECT_NEAR(run.y[at_half], run.y[0] * std::exp(0.5 * 0.5), 1e-9);
  EXPECT_LT(std::abs(run.log_error.back()), 1e-3);
}

TEST(ClosedLoop, SampledDataConvergesToContinuousAsThePeriodShrinks) {
  Loop l;
  PolynomialTransitionReference ref(1, 3, 5);
  CharacteristicsPlant plant(l.eq, l.x0, 20);
  ClosedLoopOptions options{20, 0.01, 1e-11};
  ControllerOptions c = paper_controller();
  ClosedLoopResult continuous = simulate_closed_loop(plant, ref, c, kBounds, options);
  std::vector<double> errors;
  for (double period : {0.04, 0.02, 0.01}) {
    c.sample_period = period;
    ClosedLoopResult sampled = simulate_closed_loop(plant, ref, c, kBounds, options);
    ASSERT_EQ(sampled.t.size(), continuous.t.size());
    errors.push_back(max_relative(sampled.y, continuous.y));
    EXPECT_LT(std::abs(sampled.log_error.back()), 1e-4);
  }
  // Zero-order hold: error first order in the period.
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 1.0, 0.3);
  EXPECT_NEAR(std::log2(errors[1] / errors[2]), 1.0, 0.3);
}

TEST(ClosedLoop, UpwindBaselineApproachesTheExactLoopAtFirstOrder) {
  Loop l;
  PolynomialTransitionReference ref(1, 3, 5);
  ClosedLoopOptions options{10, 0.01, 1e-11};
  CharacteristicsPlant exact(l.eq, l.x0, 10);
  ClosedLoopResult truth = simulate_closed_loop(exact, ref, paper_controller(), kBounds, options);
  std::vector<double> errors;
  for (int cells : {200, 400, 800}) {  // dt = da: exact transport, lagged birth
    UpwindPlant plant(l.model, l.x0, {cells, 1.0});
    ClosedLoopResult run = simulate_closed_loop(plant, ref, paper_controller(), kBounds, options);
    ASSERT_EQ(run.t.size(), truth.t.size());
    errors.push_back(max_relative(run.y, truth.y));
    std::printf("closed loop, upwind %d cells: max rel error in y %.3e\n", cells, errors.back());
  }
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 1.0, 0.3);
  EXPECT_NEAR(std::log2(errors[1] / errors[2]), 1.0, 0.3);
}

TEST(ClosedLoop, RejectsBadSettings) {
  Loop l;
  ConstantReference ref(1.0);
  CharacteristicsPlant plant(l.eq, l.x0, 5);
  EXPECT_THROW(simulate_closed_loop(plant, ref, paper_controller(), kBounds, {-1, 0.01, 1e-10}),
               InputError);
  EXPECT_THROW(simulate_closed_loop(plant, ref, paper_controller(), kBounds, {5, 6, 1e-10}),
               InputError);
  ControllerOptions bad = paper_controller();
  bad.gains.l2 = -1;
  EXPECT_THROW(simulate_closed_loop(plant, ref, bad, kBounds, {5, 0.01, 1e-10}), InputError);
}

}  // namespace
}  // namespace yieldtrack
