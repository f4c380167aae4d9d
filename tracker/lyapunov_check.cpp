#include <algorithm>
#include <cmath>
#include <cstdio>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/lyapunov_check.h>

namespace yieldtrack {
namespace {

// Records lhs <= rhs + tolerance * scale + 1e-14 at time t.
void record(InequalityCheck& check, double lhs, double rhs, double scale, double tolerance,
            double t) {
  double excess = (lhs - rhs) / (scale + 1e-300);
  if (excess > check.worst) {
    check.worst = excess;
    check.worst_time = t;
  }
  if (lhs - rhs > tolerance * scale + 1e-14) ++check.violations;
}

struct Profile {
  double W, C;             // ||e^{-sigma a} psi(t-a)||_inf and min{1, 1 + min_a psi(t-a)}
  double lowest, highest;  // min and max of psi(t - a) over a
};

// Max of f over [a - h, a + h] ∩ [0, A] by golden section (f unimodal near a sample maximum).
template <class F>
double refine_max(const F& f, double a, double h, double A, double sampled) {
  double lo = std::max(0.0, a - h), hi = std::min(A, a + h);
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
  for (int k = 0; k < 30; ++k) {
    if (f1 < f2) {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = f(x2);
    } else {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = f(x1);
    }
  }
  return std::max({sampled, f1, f2});
}

// Sup and inf over a in [0, A] of functions of psi(t - a): sampled, then the
// best sample refined (the sampling alone would misplace the extremes by O(h^2)).
Profile psi_profile(const CharacteristicsPlant& plant, double t, double A, double sigma,
                    int samples) {
  auto weighted = [&](double a) { return std::exp(-sigma * a) * std::abs(plant.psi(t - a)); };
  auto value = [&](double a) { return plant.psi(t - a); };
  auto negated = [&](double a) { return -plant.psi(t - a); };
  double h = A / samples;
  int jw = 0, jhi = 0, jlo = 0;
  double W = -1, high = -1e300, low = 1e300;
  for (int j = 0; j <= samples; ++j) {
    double a = A * j / samples, psi = plant.psi(t - a), w = std::exp(-sigma * a) * std::abs(psi);
    if (w > W) W = w, jw = j;
    if (psi > high) high = psi, jhi = j;
    if (psi < low) low = psi, jlo = j;
  }
  W = refine_max(weighted, jw * h, h, A, W);
  high = refine_max(value, jhi * h, h, A, high);
  low = -refine_max(negated, jlo * h, h, A, -low);
  return {W, 1 + std::min(0.0, low), low, high};
}

void evaluate_functionals(LyapunovCheck& out, const CharacteristicsPlant& plant,
                          const ClosedLoopResult& run, const Certificate& c,
                          const LyapunovCheckOptions& options) {
  double A = c.age_max, d = plant.scaling_dilution();
  double log_pi0 = std::log(plant.initial_projection());
  int samples = std::max(8, static_cast<int>(std::ceil(options.age_samples_per_unit * A)));
  Eigen::Matrix2d P;
  P << 1, -c.parameters.p1 / 2, -c.parameters.p1 / 2, c.parameters.p2;
  for (std::size_t i = 0; i < run.t.size(); ++i) {
    double t = run.t[i];
    double eta = log_pi0 + d * t - run.theta[i] - std::log(run.y_ref[i]);
    Eigen::Vector2d e(run.z1[i] - eta, run.z2[i] - d);
    Profile p = psi_profile(plant, t, A, c.parameters.sigma, samples);
    double J = e.dot(P * e);
    double Q = J + c.parameters.M / 2 * (p.W / p.C) * (p.W / p.C);
    out.t.push_back(t);
    out.eta.push_back(eta);
    out.delta.push_back(run.log_error[i] - eta);
    out.e1.push_back(e[0]);
    out.e2.push_back(e[1]);
    out.W.push_back(p.W);
    out.C.push_back(p.C);
    out.J.push_back(J);
    out.Q.push_back(Q);
    out.V.push_back(eta * eta + c.parameters.alpha1 * std::sqrt(Q) + c.parameters.alpha2 * Q);
    // ln(x/x_ref) = eta + ln(1 + psi(t - a)) is monotone in psi: extremes at min/max psi
    double deviation =
        std::max(std::abs(eta + std::log1p(p.lowest)), std::abs(eta + std::log1p(p.highest)));
    out.state.push_back(deviation + e.norm());
  }
}

void check_bounds(LyapunovCheck& out, const Certificate& c, const LyapunovCheckOptions& options) {
  out.V0 = out.V.front();
  double log_offset = std::log(out.V0) + std::max(0.0, out.V0 - 1);
  out.log10_ges_offset = log_offset / std::log(10.0);
  out.max_log10_ratio_ges = -1e300;
  for (std::size_t i = 0; i < out.t.size(); ++i) {
    double t = out.t[i];
    double log_bound = -c.rate * t / 2 + log_offset;  // (V_GES), in logs (V0 may be large)
    double log_ratio = std::log(out.V[i]) - log_bound;
    out.max_log10_ratio_ges = std::max(out.max_log10_ratio_ges, log_ratio / std::log(10.0));
    record(out.ges, log_ratio, 0.0, 1.0, options.bound_tolerance, t);
    double w = lyapunov_comparison(out.V0, c.rate, t);
    out.max_ratio_comparison = std::max(out.max_ratio_comparison, out.V[i] / w);
    record(out.comparison, out.V[i], w, w, options.bound_tolerance, t);
    double w_bound = out.W.front() * std::exp(-c.parameters.sigma * t);  // (W(psi))
    record(out.internal, out.W[i], w_bound, w_bound + 1e-12, options.bound_tolerance + 1e-6, t);
  }
}

void check_lemmas(LyapunovCheck& out, const Certificate& c, const LyapunovCheckOptions& options) {
  double gamma = c.gains.gamma, mu1 = c.terms.reference;
  auto observer_terms = [&](std::size_t i) {
    return std::pair{-2 * c.terms.observer * out.J[i], c.beta2 * out.delta[i] * out.delta[i]};
  };
  auto scalar_terms = [&](std::size_t i) {
    double eta = out.eta[i];
    return std::pair{-mu1 * eta * eta / (1 + std::abs(eta)),
                     c.mu2 * std::abs(out.e2[i] + gamma * out.delta[i])};
  };
  for (std::size_t i = 0; i + 1 < out.t.size(); ++i) {
    double h = out.t[i + 1] - out.t[i];
    auto [a0, b0] = observer_terms(i);
    auto [a1, b1] = observer_terms(i + 1);
    double scale = h * (std::abs(a0) + std::abs(b0) + std::abs(a1) + std::abs(b1)) / 2;
    record(out.observer, out.J[i + 1] - out.J[i], h * (a0 + b0 + a1 + b1) / 2, scale,
           options.increment_tolerance, out.t[i]);  // (dJ/dt)
    auto [c0, d0] = scalar_terms(i);
    auto [c1, d1] = scalar_terms(i + 1);
    scale = h * (std::abs(c0) + std::abs(d0) + std::abs(c1) + std::abs(d1)) / 2;
    double lhs = out.eta[i + 1] * out.eta[i + 1] - out.eta[i] * out.eta[i];
    record(out.scalar, lhs, h * (c0 + d0 + c1 + d1) / 2, scale, options.increment_tolerance,
           out.t[i]);  // (estimate_eta2_dot)
  }
}

}  // namespace

double lyapunov_comparison(double V0, double L, double t) {
  if (!(V0 > 0)) return 0;
  // ln w + 2 sqrt w = G; in u = ln w: g(u) = u + 2 e^{u/2}, increasing and convex.
  double G = std::log(V0) + 2 * std::sqrt(V0) - L * t;
  double u = std::log(V0);  // g(u) >= G: Newton from the right converges monotonically
  for (int k = 0; k < 200; ++k) {
    double step = (u + 2 * std::exp(u / 2) - G) / (1 + std::exp(u / 2));
    u -= step;
    if (std::abs(step) < 1e-14 * (1 + std::abs(u))) break;
  }
  return std::exp(u);
}

LyapunovCheck check_lyapunov(const CharacteristicsPlant& plant, const ClosedLoopResult& run,
                             const Certificate& certificate, const LyapunovCheckOptions& options) {
  if (run.t.size() < 2) throw InputError("run", "", "needs at least two output times");
  if (run.t.back() > plant.horizon() * (1 + 1e-12)) {
    throw InputError("run", format_number(run.t.back()), "exceeds the plant horizon");
  }
  if (!certificate.valid || !(certificate.parameters.M > 0)) {
    throw InputError("certificate", "", "the Lyapunov check needs a valid certificate");
  }
  if (std::abs(certificate.equilibrium_dilution - plant.scaling_dilution()) >
      1e-8 * (1 + std::abs(plant.scaling_dilution()))) {
    throw InputError("certificate", format_number(certificate.equilibrium_dilution),
                     "must be computed for the simulated plant (D* = " +
                         format_number(plant.scaling_dilution()) + ")");
  }
  LyapunovCheck out;
  out.rate = certificate.rate;
  out.guaranteed_V_decay = certificate.rate / 2;
  evaluate_functionals(out, plant, run, certificate, options);
  check_bounds(out, certificate, options);
  check_lemmas(out, certificate, options);
  out.observed_V_decay = fit_decay(out.t, out.V, 0, options.decay_fit).rate;
  out.observed_state_decay = fit_decay(out.t, out.state, 0, options.decay_fit).rate;
  out.guaranteed_state_decay = certificate.rate / 4;
  out.ok = out.ges.violations + out.comparison.violations + out.observer.violations +
               out.scalar.violations + out.internal.violations ==
           0;
  char line[512];
  std::snprintf(line, sizeof line,
                "V0 = %.4g; V <= bound (V_GES): %d violations (max log10 V/bound = %.3g); "
                "comparison (thm:dotV): %d (max V/w = %.3g); dJ/dt: %d; d eta^2/dt: %d; W: %d; "
                "observed V decay %.4g vs guaranteed L/2 = %.4g; state decay %.4g vs L/4 = %.4g",
                out.V0, out.ges.violations, out.max_log10_ratio_ges, out.comparison.violations,
                out.max_ratio_comparison, out.observer.violations, out.scalar.violations,
                out.internal.violations, out.observed_V_decay.value_or(std::nan("")),
                out.guaranteed_V_decay, out.observed_state_decay.value_or(std::nan("")),
                out.guaranteed_state_decay);
  out.message = line;
  return out;
}

}  // namespace yieldtrack
