// Theorem 1's lemmas along closed-loop runs on the exact plant, for initial
// profiles near and far from x_ref, and the state's decay at the sharp rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/tracker/certificate_paper.h"
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/model/validity.h>
#include <yieldtrack/tracker/asymptotic_rate.h>
#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/lyapunov_check.h>

namespace yieldtrack {
namespace {

using testing_paper::paper_equilibrium;

// A compatible profile x* (1 + c (a - b a^2)) with b = int a k~ / int a^2 k~, so that
// int k~ (a - b a^2) = 0 and x0(0) = <k, x0> holds exactly.
AgeFunction bent_profile(double scale, double c) {
  const Equilibrium& eq = paper_equilibrium();
  Eigen::VectorXd a = eq.rule().nodes, k = eq.kernel_at_nodes();
  double b = eq.rule().integrate(a.cwiseProduct(k)) /
             eq.rule().integrate(a.cwiseProduct(a).cwiseProduct(k));
  return AgeFunction::callable(
      [scale, c, b](double x) {
        return scale * paper_equilibrium().profile(x) * (1 + c * (x - b * x * x));
      },
      "bent x*");
}

LyapunovCheck run_check(const AgeFunction& x0, const YieldReference& ref, double horizon,
                        Certificate* out = nullptr) {
  const Equilibrium& eq = paper_equilibrium();
  ValidityReport v = check_validity(ref, eq.dilution(), 0.5, 1.5);
  Certificate c = compute_certificate(certificate_model(eq), certificate_reference(v),
                                      ControllerGains{2, 4, 8});
  EXPECT_TRUE(c.valid);
  CharacteristicsPlant plant(eq, x0, horizon);
  ClosedLoopOptions loop;
  loop.horizon = horizon;
  loop.output_step = 0.02;
  ControllerOptions controller;  // gamma 2, l (4, 8), z0 = (0, 0.5)
  ClosedLoopResult run = simulate_closed_loop(plant, ref, controller, {0.5, 1.5}, loop);
  if (out) *out = c;
  return check_lyapunov(plant, run, c);
}

// The lemma inequalities of the proof, checked increment by increment along the
// run (each can fail: J, eta^2 and W must decrease as fast as the lemmas say).
// V_GES and the comparison bound are not asserted: with V0 ~ 1e3..1e5 their
// factor e^{V0} puts them 10^743 and more above V, so they cannot fail.
// What can, and is checked instead: the state deviation of (thm:Linf) decays at
// the sharp rate min(|Re s1|, -alpha(M)) = 2 of the error loop, within 2 %.
void expect_lemmas_and_sharp_rate(const LyapunovCheck& check) {
  EXPECT_EQ(check.observer.violations, 0) << check.message;
  EXPECT_EQ(check.scalar.violations, 0) << check.message;
  EXPECT_EQ(check.internal.violations, 0) << check.message;
  static const double sharp =
      asymptotic_rate(compute_spectrum(paper_equilibrium()), ControllerGains{2, 4, 8}).value;
  ASSERT_TRUE(check.observed_state_decay.has_value());
  EXPECT_NEAR(*check.observed_state_decay / sharp, 1.0, 0.02);
}

TEST(CertificateLyapunov, ComparisonSolutionSolvesTheOde) {
  // w' = -L w / (1 + sqrt w), checked by central differences, and the bound (V_GES) above it.
  for (double V0 : {0.01, 1.0, 30.0}) {
    for (double t : {0.5, 3.0, 20.0}) {
      double h = 1e-4, L = 0.13;
      double w = lyapunov_comparison(V0, L, t);
      double dw = (lyapunov_comparison(V0, L, t + h) - lyapunov_comparison(V0, L, t - h)) / (2 * h);
      EXPECT_NEAR(dw, -L * w / (1 + std::sqrt(w)), 1e-6 * (1 + w));
      EXPECT_LE(w, std::exp(-L * t / 2) * V0 * std::exp(std::max(0.0, V0 - 1)) * (1 + 1e-12));
    }
    EXPECT_NEAR(lyapunov_comparison(V0, 0.13, 0), V0, 1e-12 * V0);
  }
}

TEST(CertificateLyapunov, TransitionFromSeveralProfiles) {
  PolynomialTransitionReference ref(1, 3, 5);
  for (double scale : {10.0, 0.1}) {
    AgeFunction x0 = AgeFunction::callable(
        [scale](double a) { return scale * paper_equilibrium().profile(a); }, "scaled x*");
    LyapunovCheck check = run_check(x0, ref, 20);
    expect_lemmas_and_sharp_rate(check);
    EXPECT_GT(check.V0, 1.0);  // far from x_ref
  }
  // strongly non-equilibrium, compatible: ln(x0/x_ref) varies by ~3 over the ages
  LyapunovCheck bent = run_check(bent_profile(3.0, 0.5), ref, 20);
  expect_lemmas_and_sharp_rate(bent);
  EXPECT_GT(bent.W.front(), 0.3);
  EXPECT_GT(bent.C.front(), 0.0);  // x0 > 0 (A3)
  double lo = 1e300, hi = 0;
  for (int i = 0; i <= 200; ++i) {
    double a = 0.01 * i, r = bent_profile(3.0, 0.5)(a) / paper_equilibrium().profile(a);
    lo = std::min(lo, r), hi = std::max(hi, r);
  }
  EXPECT_GT(lo, 0.0);
  EXPECT_GT(std::log(hi / lo), 2.0);
  // profiles projected onto A3 by make_compatible: the paper's shape and a steep one
  for (const char* formula : {"exp(-1.3*a)", "3*exp(-3*a) + 0.05"}) {
    AgeFunction raw = AgeFunction::formula(formula, {}, "x0");
    LyapunovCheck check = run_check(make_compatible(paper_equilibrium(), raw), ref, 20);
    expect_lemmas_and_sharp_rate(check);
  }
}

TEST(CertificateLyapunov, VDecaysAtTheSharpRate) {
  // V = eta^2 + alpha1 sqrt(Q) + alpha2 Q: for small deviations alpha1 sqrt(Q)
  // dominates, and sqrt(Q) ~ |e| + W decays at the sharp rate.
  ConstantReference ref(1.0);
  LyapunovCheck check = run_check(bent_profile(1.5, 0.5), ref, 20);
  expect_lemmas_and_sharp_rate(check);
  ASSERT_TRUE(check.observed_V_decay.has_value());
  std::printf("V decays at %.4f (guaranteed L/2 = %.4f)\n", *check.observed_V_decay,
              check.guaranteed_V_decay);
  EXPECT_NEAR(*check.observed_V_decay / 2.0, 1.0, 0.03);
}

TEST(CertificateLyapunov, EquilibriumStartOnlyObserverError) {
  // x0 = x*: psi = 0, delta = 0, W = 0; only the observer error (z0 = (0, 0.5)) moves V.
  ConstantReference ref(1.0);
  AgeFunction x0 =
      AgeFunction::callable([](double a) { return paper_equilibrium().profile(a); }, "x*");
  LyapunovCheck check = run_check(x0, ref, 20);
  expect_lemmas_and_sharp_rate(check);
  for (double d : check.delta) EXPECT_NEAR(d, 0.0, 1e-8);
  EXPECT_NEAR(check.e2.front(), -0.5, 1e-9);  // z2(0) - D* = 0.5 - 1
}

}  // namespace
}  // namespace yieldtrack
