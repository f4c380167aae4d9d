// Checks Theorem 1 along a closed-loop run on the exact plant.
//
// The exact plant gives the delay variables (x_psieta):
//   x(a,t) = x*(a) Pi(x0) exp(int_0^t (D* - D)) (1 + psi(t - a)),
// so x/x_ref - Pi/y_ref = (Pi/y_ref) psi(t - a) with x_ref = x* y_ref, and
//   eta = ln(Pi(x[t]) / y_ref),  Pi(x[t]) = Pi(x0) e^{D* t - theta(t)},
//   delta = ln(y / y_ref) - eta                                     (Y_psidelta),
//   e = z - [eta, D*]                                                (def_e(t)),
//   W = ||e^{-sigma a} psi(t - a)||_inf,  C = min{1, 1 + min_a psi(t - a)}   (W(psi)), (C(psi)),
//   Q = e^T P e + (M/2) (W / C)^2                                    (Q_zetapsi),
//   V = eta^2 + alpha1 sqrt(Q) + alpha2 Q                            (CLF_V).
// Checked on the output grid:
//   (V_GES)      V(t) <= e^{-L t/2} V0 e^{max(0, V0 - 1)};
//   (thm:dotV)   through its comparison solution w(t), ln w + 2 sqrt w = ln V0 + 2 sqrt V0 - L t,
//                which bounds V when V' <= -L V/(1 + sqrt V);
//   (dJ/dt)      J(t+h) - J(t) <= int (-2 beta1 J + beta2 delta^2)   (trapezoid);
//   (estimate_eta2_dot)  eta^2(t+h) - eta^2(t) <= int (-mu1 eta^2/(1+|eta|) + mu2 |e2 + gamma
//   delta|); (W(psi))     W(t) <= W(0) e^{-sigma t}.
// The increments are compared with a tolerance for the discretisation:
// tolerance * h * (sum of the absolute values of the integrand terms) + 1e-14.
// The observed decay rates of V and of the state deviation of (thm:Linf)
//   s(t) = ||ln x/x_ref||_inf + |e| = max_a |eta + ln(1 + psi(t - a))| + |e|
// are least-squares fits of their logarithms on the last part above the noise floor.
//
// Thread safety: pure functions of their arguments; safe to call from any thread.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/decay_fit.h>

namespace yieldtrack {

struct LyapunovCheckOptions {
  int age_samples_per_unit = 32;      // age samples for the sup and min over [0, A], then refined
  double bound_tolerance = 1e-9;      // relative slack for V <= bound
  double increment_tolerance = 0.05;  // relative slack for the integrated lemma inequalities
  DecayFitOptions decay_fit;          // the observed rates of V and of the state deviation
};

struct InequalityCheck {
  int violations = 0;
  double worst = -1e300;  // largest (lhs - rhs) / scale; <= 0 means satisfied
  double worst_time = 0;
};

struct LyapunovCheck {
  std::vector<double> t, V, Q, J, eta, delta, e1, e2, W, C;
  std::vector<double> state;  // ||ln x/x_ref||_inf + |e|  (thm:Linf)
  double V0 = 0;
  double log10_ges_offset = 0;      // log10(V0 e^{max(0, V0 - 1)})
  double max_log10_ratio_ges = 0;   // max_t log10(V / bound_GES)
  double max_ratio_comparison = 0;  // max_t V / w
  InequalityCheck ges, comparison, observer, scalar, internal;
  std::optional<double> observed_V_decay;      // fitted r in V ~ e^{-r t}
  double guaranteed_V_decay = 0;               // L / 2
  std::optional<double> observed_state_decay;  // fitted r in s(t) ~ e^{-r t}
  double guaranteed_state_decay = 0;           // L / 4
  double rate = 0;                             // L used
  bool ok = false;                             // no violations anywhere
  std::string message;                         // one line with the figures
};

// `plant` must be the plant the run used (horizon >= the run's); `certificate`
// must be valid and computed for the plant's model (its D* is checked).
LyapunovCheck check_lyapunov(const CharacteristicsPlant& plant, const ClosedLoopResult& run,
                             const Certificate& certificate,
                             const LyapunovCheckOptions& options = {});

// The comparison solution w(t) of w' = -L w/(1 + sqrt w), w(0) = V0 (exact, by Newton).
double lyapunov_comparison(double V0, double L, double t);

}  // namespace yieldtrack
