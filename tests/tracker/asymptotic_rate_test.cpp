// The sharp asymptotic rate r = min(|Re s1|, -alpha(M)) against the decay
// observed on the exact plant (paper's system: the gains bind; a wider kernel:
// the population binds; sampled data), the closed-form pole placement against
// eig(M), and the sampled loop matrix against a fine integration of the loop.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "tests/tracker/paper_example.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/tracker/asymptotic_rate.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/metrics.h>

namespace yieldtrack {
namespace {

// A model with the paper's shape on ages [0, A]: k = k0 a (A - a), D* = 1.
AgeModel kernel_model(double age_max) {
  ModelSpec spec;
  spec.age_max = age_max;
  spec.mortality = {"0.1", {}, {}, "mortality"};
  spec.birth_kernel = {"k0*a*(A-a)", {}, {}, "birth_kernel"};
  spec.output_weight = {"1.0", {}, {}, "output_weight"};
  spec.constants = {{"k0", 2.0}, {"A", age_max}};
  spec.dilution_min = 0.5;
  spec.dilution_max = 1.5;
  spec.calibrate = Calibration{"k0", 1.0};
  return build_model(spec);
}

struct Observed {
  AsymptoticRate sharp;
  TrackingMetrics metrics;
};

// The paper's start-up: x0 = 1.2481 e^{-1.3 a} + 0.08342 a (2 - a) (the printed
// profile made compatible, A3) and the transition 1 -> 3 of duration 5.
AgeFunction paper_profile() {
  return AgeFunction::callable(
      [](double a) {
        return 1.24810534099089 * std::exp(-1.3 * a) + 0.0834207165420619 * a * (2 - a);
      },
      "paper x0");
}

Observed observe(const AgeModel& model, const ControllerGains& gains, double horizon,
                 double sample_period = 0, bool paper_start = false) {
  Equilibrium eq = Equilibrium::compute(model);
  AgeFunction x0 = paper_start ? paper_profile() : testing::perturbed_profile(eq);
  CharacteristicsPlant plant(eq, x0, horizon);
  ControllerOptions controller;
  controller.gains = gains;
  controller.sample_period = sample_period;
  PolynomialTransitionReference ref = paper_start ? PolynomialTransitionReference(1, 3, 5)
                                                  : PolynomialTransitionReference(1, 1.2, 2);
  ClosedLoopResult run = simulate_closed_loop(plant, ref, controller, {0.5, 1.5},
                                              ClosedLoopOptions{horizon, 0.01, 1e-11});
  return {asymptotic_rate(compute_spectrum(eq), gains, sample_period),
          compute_metrics(run, {0.5, 1.5})};
}

void expect_within_one_percent(const Observed& o, const char* label) {
  ASSERT_TRUE(o.metrics.decay_rate.has_value()) << label;
  std::printf("%s: sharp %.5f (%s; gap %.5f, controller %.5f), observed %.5f on [%.2f, %.2f]\n",
              label, o.sharp.value, o.sharp.limited_by.c_str(), o.sharp.spectral_gap.value_or(0),
              o.sharp.controller_rate, *o.metrics.decay_rate, o.metrics.decay_fit_start,
              o.metrics.decay_fit_end);
  EXPECT_NEAR(*o.metrics.decay_rate / o.sharp.value, 1.0, 0.01) << label;
}

TEST(AsymptoticRate, PaperSystemIsLimitedByTheGains) {
  // All modes of M have Re = -2 and |Re s1| = 2.017 is close: over a window that
  // ends at the round-off floor the envelope's rate depends a little on how x0
  // excites them (2.03 from the perturbed profile of the other tests).
  Observed o = observe(testing::paper_model(), {2, 4, 8}, 20, 0, true);
  EXPECT_EQ(o.sharp.limited_by, "controller");
  EXPECT_NEAR(o.sharp.controller_rate, 2.0, 1e-12);  // eig M = {-2, -2 +- 2j}
  ASSERT_TRUE(o.sharp.spectral_gap.has_value());
  EXPECT_NEAR(*o.sharp.spectral_gap, 2.0169, 1e-4);  // the paper's Re s1 = -2.02
  expect_within_one_percent(o, "paper, gains (2, 4, 8)");
}

TEST(AsymptoticRate, WideKernelIsLimitedByThePopulation) {
  Observed o = observe(kernel_model(4.0), {2, 4, 8}, 30);
  EXPECT_EQ(o.sharp.limited_by, "population");
  ASSERT_TRUE(o.sharp.spectral_gap.has_value());
  EXPECT_LT(*o.sharp.spectral_gap, 0.9 * o.sharp.controller_rate);
  expect_within_one_percent(o, "A = 4, gains (2, 4, 8)");
}

TEST(AsymptoticRate, FastGainsOnThePaperSystemMeetThePopulation) {
  Observed o = observe(testing::paper_model(), {5, 10, 50}, 20);  // eig M = {-5, -5 +- 5j}
  EXPECT_EQ(o.sharp.limited_by, "population");
  expect_within_one_percent(o, "paper, gains (5, 10, 50)");
}

TEST(AsymptoticRate, SampledDataDecaysAtTheDiscreteLoopRate) {
  // gamma = 1 with a faster observer (-3 +- 1.73j): the discrete modes are well apart
  Observed o = observe(testing::paper_model(), {1, 6, 12}, 30, 0.25);
  EXPECT_EQ(o.sharp.limited_by, "controller");
  EXPECT_GT(std::abs(o.sharp.controller_rate - 1.0), 0.02);  // not the continuous rate
  expect_within_one_percent(o, "paper, gains (1, 6, 12), T = 0.25");
}

// Roots of (s + gamma)(s^2 + l1 s + l2), the closed form of det(sI - M).
std::vector<std::complex<double>> closed_form_poles(const ControllerGains& g) {
  std::complex<double> root = std::sqrt(std::complex<double>(g.l1 * g.l1 - 4 * g.l2));
  return {-g.gamma, 0.5 * (-g.l1 + root), 0.5 * (-g.l1 - root)};
}

TEST(AsymptoticRate, ClosedFormPolesAreTheEigenvaluesOfM) {
  for (ControllerGains g : {ControllerGains{2, 4, 8}, ControllerGains{3, 1, 5},
                            ControllerGains{0.5, 6, 5}, place_gains(1.3, 2.0)}) {
    Eigen::Vector3cd eig = error_loop_matrix(g).eigenvalues();
    for (auto pole : closed_form_poles(g)) {
      double nearest = HUGE_VAL;
      for (int i = 0; i < 3; ++i) nearest = std::min(nearest, std::abs(eig(i) - pole));
      EXPECT_LT(nearest, 1e-9) << "pole " << pole.real() << " + " << pole.imag() << "j";
    }
  }
  // gains (3, 1, 5): observer poles -0.5 +- 2.18j are slower than gamma
  EXPECT_NEAR(controller_rate({3, 1, 5}), 0.5, 1e-12);
  // gains (0.5, 6, 5): observer poles -1, -5; gamma is slowest
  EXPECT_NEAR(controller_rate({0.5, 6, 5}), 0.5, 1e-12);
}

TEST(AsymptoticRate, PlacedGainsReachTheRequestedRate) {
  for (double r : {0.2, 1.0, 1.9}) {
    ControllerGains g = place_gains(r, 2.0169);
    Eigen::Vector3cd eig = error_loop_matrix(g).eigenvalues();
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(eig(i).real(), -r, 1e-9 * (1 + r));
  }
  EXPECT_THROW(place_gains(2.0169, 2.0169), InputError);
  EXPECT_THROW(place_gains(3.0, 2.0169), InputError);
  EXPECT_THROW(place_gains(0.0, 2.0169), InputError);
  try {
    place_gains(2.5, 2.0169);
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("2.0169"), std::string::npos) << error.what();
  }
}

// One period of the unsaturated sampled loop, integrated by RK4 from the
// paper's equations: theta~' = D - D* with D held, z' = (z_dot) with its input held.
Eigen::Vector3d sampled_period_by_rk4(const ControllerGains& g, double period,
                                      const Eigen::Vector3d& x0) {
  const double dstar = 1.0;
  double e = x0(0), z1 = x0(1), z2 = x0(2) + dstar;
  double d = z2 + g.gamma * e;  // D_FF = 0
  double u1 = g.l1 * e - d, u2 = g.l2 * e;
  const int n = 4000;
  const double h = period / n;
  Eigen::Vector3d s(e, z1, z2);  // (e(t), z1, z2)
  auto f = [&](const Eigen::Vector3d& v) {
    return Eigen::Vector3d(-(d - dstar), -g.l1 * v(1) + v(2) + u1, -g.l2 * v(1) + u2);
  };
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d k1 = f(s), k2 = f(s + h / 2 * k1), k3 = f(s + h / 2 * k2), k4 = f(s + h * k3);
    s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return {s(0), s(1), s(2) - dstar};
}

TEST(AsymptoticRate, SampledLoopMatrixMatchesFineIntegration) {
  ControllerGains g{2, 4, 8};
  const double period = 0.3;
  Eigen::Matrix3d md = sampled_error_loop_matrix(g, period);
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d unit = Eigen::Vector3d::Unit(j);
    EXPECT_LT((md * unit - sampled_period_by_rk4(g, period, unit)).norm(), 1e-11) << j;
  }
  // fast sampling tends to the continuous loop
  double previous = HUGE_VAL;
  for (double t : {0.1, 0.01, 0.001}) {
    double gap = std::abs(controller_rate(g, t) - 2.0);
    EXPECT_LT(gap, previous);
    previous = gap;
  }
  EXPECT_LT(previous, 0.01);
}

}  // namespace
}  // namespace yieldtrack
