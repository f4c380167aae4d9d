// Theorem 1 certificate on the paper's trial system (A = 2, mu = 0.1,
// k = k0 a (2 - a), p = 1, D in [0.5, 1.5], k0 calibrated for D* = 1),
// gamma = 2, l = (4, 8), polynomial transition 1 -> 3 of duration 5.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "tests/tracker/certificate_paper.h"
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/model/validity.h>
#include <yieldtrack/tracker/certificate.h>

namespace yieldtrack {
namespace {

struct CertificatePaper {
  const Equilibrium& eq = testing_paper::paper_equilibrium();
  CertificateModel model = certificate_model(eq);
};
const CertificatePaper& certificate_paper() {
  static const CertificatePaper p;
  return p;
}

Certificate transition_certificate(const CertificateOptions& options = {}) {
  PolynomialTransitionReference ref(1, 3, 5);
  ValidityReport v = check_validity(ref, certificate_paper().eq.dilution(), 0.5, 1.5);
  return compute_certificate(certificate_paper().model, certificate_reference(v),
                             ControllerGains{2, 4, 8}, options);
}

// Adaptive Simpson, an independent quadrature.
double simpson(const std::function<double(double)>& f, double a, double b, double tol,
               int depth = 0) {
  double c = 0.5 * (a + b), fa = f(a), fb = f(b), fc = f(c);
  double whole = (b - a) / 6 * (fa + 4 * fc + fb);
  double left = (c - a) / 6 * (fa + 4 * f(0.5 * (a + c)) + fc);
  double right = (b - c) / 6 * (fc + 4 * f(0.5 * (c + b)) + fb);
  if (depth > 18 || std::abs(left + right - whole) < 15 * tol) {
    return left + right + (left + right - whole) / 15;
  }
  return simpson(f, a, c, tol / 2, depth + 1) + simpson(f, c, b, tol / 2, depth + 1);
}

// The weighted B3 integral from scratch: k~ = k0 a (2-a) e^{-c a}, c = D* + mu,
// with the tail int_a^2 k~ in closed form (antiderivative of (2a - a^2) e^{-c a})
// and adaptive Simpson for the rest.
double b3_by_simpson(double lambda, double sigma) {
  double k0 = certificate_paper().eq.model().constants.at("k0"),
         c = certificate_paper().eq.dilution() + 0.1;
  auto kt = [&](double a) { return k0 * a * (2 - a) * std::exp(-c * a); };
  auto F = [&](double a) {  // d/da F = (2a - a^2) e^{-c a}
    double i1 = -std::exp(-c * a) * (a / c + 1 / (c * c));
    double i2 = -std::exp(-c * a) * (a * a / c + 2 * a / (c * c) + 2 / (c * c * c));
    return 2 * i1 - i2;
  };
  double mean = simpson([&](double s) { return s * kt(s); }, 0, 2, 1e-13);
  auto tail = [&](double a) { return k0 * (F(2) - F(a)); };
  auto f = [&](double a) {
    return std::exp(sigma * a) * std::abs(kt(a) - lambda * tail(a) / mean);
  };
  // split at the sign change of the integrand's inner function
  double lo = 0, hi = 2;
  std::vector<double> cuts{0};
  for (int i = 1; i <= 400; ++i) {
    double a0 = (i - 1) * 0.005, a1 = i * 0.005;
    auto g = [&](double a) { return kt(a) - lambda * tail(a) / mean; };
    if (g(a0) * g(a1) < 0) {
      lo = a0, hi = a1;
      for (int k = 0; k < 60; ++k) {
        double m = 0.5 * (lo + hi);
        (g(lo) * g(m) <= 0 ? hi : lo) = m;
      }
      cuts.push_back(0.5 * (lo + hi));
    }
  }
  cuts.push_back(2);
  double total = 0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    total += simpson(f, cuts[i], cuts[i + 1], 1e-11);
  return total;
}

// mu1 of the transition with sup y'/y sampled densely; inf is 0 (monotone transition).
double sampled_mu1() {
  PolynomialTransitionReference ref(1, 3, 5);
  double sup = 0;
  for (int i = 0; i <= 200000; ++i) sup = std::max(sup, ref.log_derivative(5.0 * i / 200000));
  return 2 * std::min({1.0, 1 - 0.5 - sup, 1.5 - 1 + 0.0});
}

// (def_L(yref)) written out for the paper's system (A = 2, D in [0.5, 1.5], gamma = 2).
double theorem_rate(const Certificate& c, double s, double M, double a1) {
  double beta = std::min(c.terms.observer, s - std::exp(2 * s * 2) * c.beta2 / M);
  return std::min(
      beta - 8 * (1.5 - 0.5) / a1 *
                 (1 / (2 * std::sqrt(c.K1)) + std::sqrt(2.0) * std::exp(2 * s) / std::sqrt(M)),
      c.terms.reference);
}

TEST(CertificateTheorem, PaperTransitionFigures) {
  Certificate c = transition_certificate();
  EXPECT_TRUE(c.valid) << (c.reasons.empty() ? "" : c.reasons.front());
  EXPECT_NEAR(c.terms.internal, 0.7727, 5e-4);
  EXPECT_NEAR(c.terms.observer, 0.1814, 5e-4);
  EXPECT_NEAR(c.parameters.p1, 0.889, 5e-3);
  EXPECT_NEAR(c.parameters.p2, 0.347, 5e-3);
  EXPECT_NEAR(c.terms.reference, 0.1497, 5e-4);
  EXPECT_EQ(c.binding, "reference");
  // the supremum is the reference term, here from an independent sampling of y'/y
  EXPECT_NEAR(c.rate_supremum, sampled_mu1(), 1e-6);
  // default: 90 % of the supremum, never above it
  EXPECT_GE(c.rate, 0.9 * c.rate_supremum * (1 - 1e-6));
  EXPECT_LT(c.rate, c.rate_supremum);
}

TEST(CertificateTheorem, ReferenceTermFromIndependentSampling) {
  double mu1 = sampled_mu1();
  EXPECT_NEAR(transition_certificate().terms.reference, mu1, 1e-6);
  // the correct (mu1(yref)) form; the printed (def_L(yref)) would use inf in the
  // first margin and give min(2,gamma) min{1, 0.5 - 0, 0.5 + sup} = 2 * 0.5 = 1.
  EXPECT_LT(mu1, 0.5);
}

TEST(CertificateTheorem, RateMatchesTheoremFormula) {
  Certificate c = transition_certificate();
  double s = c.parameters.sigma, M = c.parameters.M, a1 = c.parameters.alpha1;
  double beta = std::min(c.terms.observer, s - std::exp(2 * s * 2) * c.beta2 / M);
  EXPECT_NEAR(c.rate, theorem_rate(c, s, M, a1), 1e-12);
  EXPECT_NEAR(c.beta, beta, 1e-12);
  // the lower bounds of the proof hold for the parameters used
  EXPECT_GT(M * s, c.beta2 * std::exp(2 * s * 2));
  EXPECT_LT(s, c.terms.internal);
  EXPECT_LT(c.weighted_b3_integral, 1.0);
}

TEST(CertificateTheorem, B3BySecondQuadrature) {
  const CertificatePaper& p = certificate_paper();
  B3Check b3 = check_b3(p.eq);
  ASSERT_TRUE(b3.ok);
  EXPECT_NEAR(b3_integral(p.eq, b3.lambda, 0.0), b3_by_simpson(b3.lambda, 0.0), 1e-6);
  EXPECT_NEAR(b3.value, b3_by_simpson(b3.lambda, 0.0), 1e-6);
  Certificate c = transition_certificate();
  EXPECT_NEAR(c.weighted_b3_integral, b3_by_simpson(c.parameters.lambda, c.parameters.sigma), 1e-6);
  // At sigma_max the best lambda reaches 1 (to the tolerance of the search).
  EXPECT_NEAR(b3_by_simpson(b3.lambda_at_sigma_max, b3.sigma_max), 1.0, 2e-4);
  EXPECT_GT(b3_by_simpson(b3.lambda_at_sigma_max, b3.sigma_max + 0.01), 1.0);
}

// The chosen sigma has a proven margin: the weighted B3 integral plus the
// bound of its quadrature error stays below 1, and the bound covers the
// independent Simpson quadrature. A fixed sigma 1e-7 below sigma_max, where
// the integral is within 1e-6 of 1, is refused: the bound says it may reach 1.
TEST(CertificateTheorem, B3MarginIsProven) {
  const Certificate c = transition_certificate();
  ASSERT_TRUE(c.valid);
  EXPECT_GT(c.b3_enclosure_cells, 0);
  EXPECT_GT(c.b3_quadrature_error_bound, 0.0);
  EXPECT_LT(c.weighted_b3_integral + c.b3_quadrature_error_bound, 1.0);
  EXPECT_LE(
      std::abs(b3_by_simpson(c.parameters.lambda, c.parameters.sigma) - c.weighted_b3_integral),
      c.b3_quadrature_error_bound);
  CertificateOptions options;
  options.sigma = c.terms.internal - 1e-7;
  const Certificate near = transition_certificate(options);
  EXPECT_FALSE(near.valid);
  EXPECT_GT(near.weighted_b3_integral, 1.0 - 1e-6);
  EXPECT_LT(near.weighted_b3_integral, 1.0);
  EXPECT_GE(near.weighted_b3_integral + near.b3_quadrature_error_bound, 1.0);
  bool named = false;
  for (const std::string& r : near.reasons) named = named || r.find("may reach 1") != r.npos;
  EXPECT_TRUE(named);
}

TEST(CertificateTheorem, TradeoffIsMonotone) {
  Certificate c = transition_certificate();
  ASSERT_GE(c.tradeoff.size(), 3u);
  for (std::size_t i = 1; i < c.tradeoff.size(); ++i) {
    EXPECT_GT(c.tradeoff[i].rate, c.tradeoff[i - 1].rate);
    EXPECT_GE(c.tradeoff[i].log10_overshoot, c.tradeoff[i - 1].log10_overshoot - 1e-9);
    EXPECT_NEAR(c.tradeoff[i].rate, c.tradeoff[i].fraction * c.rate_supremum,
                1e-6 * c.rate_supremum);
  }
}

// Each row of the trade-off table is the smallest overshoot among the choices
// that reach its rate: no point of a fine grid over (sigma, ln M, alpha1) that
// reaches the rate (by theorem_rate) has a smaller kappa.
TEST(CertificateTheorem, TradeoffRowsBeatAGridSearch) {
  Certificate c = transition_certificate();
  const double sigma_max = c.terms.internal, z = c.overshoot_deviation;
  for (const CertificateTradeoff& row : c.tradeoff) {
    const double target = row.fraction * c.rate_supremum;
    double best = std::numeric_limits<double>::infinity();
    for (int i = 1; i < 80; ++i) {
      const double s = target + (sigma_max - target) * i / 80.0;
      const double M_least = std::exp(4 * s) * c.beta2 / (s - target);
      for (int j = 1; j <= 80; ++j) {
        const double M = M_least * std::pow(1e4, j / 80.0);
        // the least alpha1 reaching the target: the first term of theorem_rate equals it
        const double beta = std::min(c.terms.observer, s - std::exp(4 * s) * c.beta2 / M);
        const double F =
            8 * (1.5 - 0.5) *
            (1 / (2 * std::sqrt(c.K1)) + std::sqrt(2.0) * std::exp(2 * s) / std::sqrt(M));
        const double a_least = F / (beta - target);
        for (double factor : {1.0, 1.001, 1.01, 1.1, 2.0}) {
          const double a1 = a_least * factor;
          if (theorem_rate(c, s, M, a1) < target * (1 - 1e-9)) continue;
          best = std::min(best, log10_overshoot(c, s, M, a1, 1.0, z));
        }
      }
    }
    ASSERT_TRUE(std::isfinite(best)) << row.fraction;
    EXPECT_LE(row.log10_overshoot, best * (1 + 1e-9)) << "fraction " << row.fraction;
    EXPECT_GE(row.rate, target * (1 - 1e-9));
    EXPECT_GT(row.log10_overshoot, 0.9 * best);  // the grid comes close: it is a real comparison
  }
}

// At each row's sigma, the M chosen is the kink of beta = min(beta1,
// sigma - e^{2 sigma A} beta2 / M), and a fine scan of ln M around it (with
// the least alpha1 that reaches the row's rate) finds no smaller overshoot.
TEST(CertificateTheorem, TradeoffMIsTheKinkOfBetaAndNoNearbyMIsBetter) {
  Certificate c = transition_certificate();
  const double z = c.overshoot_deviation;
  for (const CertificateTradeoff& row : c.tradeoff) {
    const double target = row.fraction * c.rate_supremum, s = row.sigma;
    const double kink = std::exp(4 * s) * c.beta2 / (s - c.terms.observer);
    EXPECT_NEAR(row.M, kink, 1e-12 * kink) << "fraction " << row.fraction;
    int below = 0, above = 0;  // feasible M compared on each side
    for (int j = -400; j <= 400; ++j) {
      const double M = row.M * std::exp(0.005 * j);
      const double beta = std::min(c.terms.observer, s - std::exp(4 * s) * c.beta2 / M);
      if (j == 0 || !(beta > target)) continue;
      const double F =
          8 * (1.5 - 0.5) *
          (1 / (2 * std::sqrt(c.K1)) + std::sqrt(2.0) * std::exp(2 * s) / std::sqrt(M));
      const double a_least = F / (beta - target);
      EXPECT_GE(log10_overshoot(c, s, M, a_least, 1.0, z), row.log10_overshoot)
          << "fraction " << row.fraction << ", M = " << M;
      ++(j < 0 ? below : above);
    }
    EXPECT_GT(below, 0) << row.fraction;  // below the kink beta falls, and soon reaches T
    EXPECT_EQ(above, 400) << row.fraction;
  }
}

TEST(CertificateTheorem, OvershootCapIsRespected) {
  Certificate base = transition_certificate();
  double cap = base.tradeoff[1].log10_overshoot;  // what 50 % costs
  CertificateOptions o;
  o.log10_overshoot_cap = cap;
  Certificate c = transition_certificate(o);
  EXPECT_TRUE(c.valid);
  EXPECT_LE(c.log10_overshoot, cap + 1e-6);
  EXPECT_GE(c.rate, base.tradeoff[1].rate * (1 - 1e-6));  // at least the 50 % rate
  o.log10_overshoot_cap = 0.0;                            // kappa <= 1: impossible
  Certificate impossible = transition_certificate(o);
  EXPECT_TRUE(impossible.valid);
  EXPECT_FALSE(impossible.notes.empty());
}

TEST(CertificateTheorem, FixedParametersAreCheckedAgainstTheProof) {
  CertificateOptions o;
  o.sigma = 0.5;
  o.M = 1e4;
  o.alpha1 = 1e4;
  Certificate c = transition_certificate(o);
  EXPECT_TRUE(c.valid);
  EXPECT_DOUBLE_EQ(c.parameters.sigma, 0.5);
  EXPECT_NEAR(c.rate, theorem_rate(c, 0.5, 1e4, 1e4), 1e-12);
  o.M = 1.0;  // below e^{2 sigma A} beta2 / sigma
  Certificate bad = transition_certificate(o);
  EXPECT_FALSE(bad.valid);
  ASSERT_FALSE(bad.reasons.empty());
  EXPECT_NE(bad.reasons.front().find("M ="), std::string::npos);
  o.M = 1e4;
  o.sigma = 0.9;  // beyond sigma_max
  EXPECT_FALSE(transition_certificate(o).valid);
}

TEST(CertificateTheorem, InvalidCasesGiveReasons) {
  const CertificatePaper& p = certificate_paper();
  RampReference ramp(0.3, 0.75);  // sup y'/y = 2.5 > 0.5: not in Y
  ValidityReport v = check_validity(ramp, p.eq.dilution(), 0.5, 1.5);
  Certificate c = compute_certificate(p.model, certificate_reference(v), ControllerGains{2, 4, 8});
  EXPECT_FALSE(c.valid);
  ASSERT_FALSE(c.reasons.empty());
  EXPECT_NE(c.reasons.front().find("B2"), std::string::npos);

  PolynomialTransitionReference ref(1, 3, 5);
  ValidityReport ok = check_validity(ref, p.eq.dilution(), 0.5, 1.5);
  Certificate no_observer =
      compute_certificate(p.model, certificate_reference(ok), ControllerGains{2, 4, 0});
  EXPECT_FALSE(no_observer.valid);
  ASSERT_FALSE(no_observer.reasons.empty());
  EXPECT_NE(no_observer.reasons.front().find("ineq_p12"), std::string::npos);

  CertificateOptions bad_p;
  bad_p.p1 = 1.0;
  bad_p.p2 = 0.1;  // p1^2 > 4 p2
  EXPECT_FALSE(transition_certificate(bad_p).valid);

  CertificateModel b1 = p.model;
  b1.dilution_min = 1.2;  // D* = 1 outside (1.2, 1.5)
  b1.b1 = false;
  Certificate c1 = compute_certificate(b1, certificate_reference(ok), ControllerGains{2, 4, 8});
  EXPECT_FALSE(c1.valid);
  EXPECT_NE(c1.reasons.front().find("B1"), std::string::npos);
}

// VALID needs A1 proven: the paper's model with its kernel as a callable (the
// same values, no enclosure) gets the same terms but NOT VALID, with A1's
// message as the reason; the formula model's certificate names no A1 reason.
TEST(CertificateTheorem, SampledA1IsNotEnoughForValid) {
  const CertificatePaper& p = certificate_paper();
  EXPECT_TRUE(p.model.a1) << p.model.a1_message;
  AgeModel sampled = p.eq.model();
  const AgeFunction k = sampled.birth_kernel;
  sampled.birth_kernel = AgeFunction::callable([k](double a) { return k(a); }, "k as a callable");
  const Equilibrium eq = Equilibrium::compute(sampled);
  const CertificateModel model = certificate_model(eq);
  EXPECT_FALSE(model.a1);
  PolynomialTransitionReference ref(1, 3, 5);
  const CertificateReference r =
      certificate_reference(check_validity(ref, eq.dilution(), 0.5, 1.5));
  const Certificate c = compute_certificate(model, r, ControllerGains{2, 4, 8});
  EXPECT_FALSE(c.valid);
  ASSERT_FALSE(c.reasons.empty());
  EXPECT_EQ(c.reasons.front().rfind("A1 not proven: k(a) is a callable", 0), 0u)
      << c.reasons.front();
  const Certificate proven = compute_certificate(p.model, r, ControllerGains{2, 4, 8});
  EXPECT_TRUE(proven.valid);
  EXPECT_NEAR(c.terms.internal, proven.terms.internal, 1e-12);
}

TEST(CertificateTheorem, FastTransitionOutsideClass) {
  // t_Delta = 4 < 4.25 (docs/equations.md, item 3): sup y'/y > 0.5, so B2 fails.
  PolynomialTransitionReference ref(1, 3, 4);
  ValidityReport v = check_validity(ref, certificate_paper().eq.dilution(), 0.5, 1.5);
  Certificate c = compute_certificate(certificate_paper().model, certificate_reference(v),
                                      ControllerGains{2, 4, 8});
  EXPECT_FALSE(c.valid);
  EXPECT_LT(c.terms.reference, 0);
}

}  // namespace
}  // namespace yieldtrack
