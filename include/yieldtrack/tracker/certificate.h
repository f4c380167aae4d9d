// The certificate of Theorem 1 (thm:GES): the guaranteed convergence rate
//   L(y_ref) = min( beta - 8 (D_max - D_min)/alpha1 [1/(gamma sqrt K1) + sqrt2 e^{sigma A}/sqrt M],
//                   mu1(y_ref) )                                            (def_L(yref))
//   beta     = min(beta1, sigma - e^{2 sigma A} beta2 / M)                  (estimate_Qdot)
//   mu1      = min(2, gamma) min{1, D* - D_min - sup y'/y, D_max - D* + inf y'/y}   (mu1(yref))
// of the Lyapunov functional V (CLF_V): V(t) <= e^{-L t/2} V0 e^{max(0, V0 - 1)} (V_GES), and
// of the state bound (thm:Linf), which decays at L/4.
//
// NOTE the paper's (def_L(yref)) swaps inf and sup in the reference term; the
// proof (Lemma 3, (mu1(yref)) and (def_mu1)) needs the margins
//   D* - D_min - sup(y'/y)   and   D_max - D* + inf(y'/y),
// which is what is used here (docs/equations.md, item 4).
//
// Free analysis parameters: (p1, p2) subject to (ineq_p12) (chosen to maximise
// beta1, tracker/observer_certificate.h), sigma in (0, sigma_max) where
// sigma_max is the sup of sigma satisfying the weighted B3 inequality
//   int_0^A e^{sigma a} |k~(a) - lambda int_a^A k~ / int s k~| da < 1
// for some lambda, M > e^{2 sigma A} beta2 / sigma, alpha1 above the bound
// that makes the first term of L positive, alpha2 > 0. Letting M, alpha1 -> inf
// and sigma -> sigma_max gives the supremum min(beta1, sigma_max, mu1); finite
// choices trade rate against the overshoot function kappa of (thm:Linf),
// evaluated here through (Linf_estimate_V_0), (kappa_V), (kappa_Q), (kappa_psi):
//   kappa(z) = K~(kappa_V(z)),  K~(V) = (V^{1/2} + [sqrt2 e^{sigma A}/(alpha1 sqrt M)
//              + 1/(sqrt K1 alpha1)] V) e^{max(0, V - 1)},
//   kappa_V(z) = z^2 + alpha1 sqrt(kappa_Q) + alpha2 kappa_Q,
//   kappa_Q(z) = (K2 + M/2)(z + e^{2z}(e^{2z} - 1))^2.
// kappa is astronomically large (the e^{V0} factor); it is reported as log10.
//
// Thread safety: the functions keep no state (their NLopt optimisers are local to each call) and
// are safe to call from any thread; the results are plain values.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/standing_assumptions.h>
#include <yieldtrack/model/validity.h>
#include <yieldtrack/tracker/asymptotic_rate.h>
#include <yieldtrack/tracker/b3_margin.h>
#include <yieldtrack/tracker/controller.h>
#include <yieldtrack/tracker/observer_certificate.h>

namespace yieldtrack {

struct CertificateOptions {
  // Default choice of (sigma, M, alpha1): the smallest overshoot kappa(z0)
  // among the choices that reach this fraction of the supremum rate.
  double target_fraction = 0.9;
  // Alternative: the largest rate with kappa(z0) <= cap (log10 of the cap).
  std::optional<double> log10_overshoot_cap;
  double overshoot_deviation = 0.1;  // z0 = ||ln x0/x_ref||_inf + |e0| where kappa is evaluated
  // User-fixed parameters (the others are still chosen).
  std::optional<double> sigma, M, alpha1, p1, p2;
  double alpha2 = 1.0;  // any alpha2 > 0 works (Theorem 1); only kappa and V depend on it
  std::vector<double> tradeoff_fractions{0.25, 0.5, 0.75, 0.9, 0.99};
  ObserverOptimisationOptions observer;
};

// Throws InputError(field, value, rule) for options no certificate can use,
// the field named as its key ("target_fraction", "overshoot_cap",
// "overshoot_deviation", "sigma", "M", "alpha1", "alpha2", "p1", "p2"):
// target_fraction in (0, 1), overshoot_cap finite, overshoot_deviation,
// alpha2 and the fixed sigma, M, alpha1 positive and finite, p1 and p2
// finite. Every front end (the CLI, Python, the pipeline reader) calls it.
// Whether a fixed sigma, M or alpha1 lies in the range the proof admits
// depends on the model: compute_certificate reports it in
// Certificate::rejected_parameters.
void validate(const CertificateOptions& options);

// The model data the certificate needs, computed once per model (B1, B3).
struct CertificateModel {
  double equilibrium_dilution = 0;  // D*
  double dilution_min = 0, dilution_max = 0;
  double age_max = 0;          // A: the end of the effective support (AgeModel::age_max)
  double written_age_max = 0;  // A as written (AgeModel::written_age_max())
  bool a1 = false;             // check_a1(): k, p, mu >= 0 proven (a sampled A1 is not enough)
  std::string a1_message;
  bool a2 = false;  // 0 <= D_min < D_max
  std::string a2_message;
  bool b1 = false;  // D* in (D_min, D_max)
  // A3 (x0 > 0 and (BC)) proven for the initial profile the claim is about;
  // true when no profile is involved.
  bool a3 = true;
  std::string a3_message;
  bool b3 = false;  // check_b3().ok
  std::string b3_message;
  double b3_value = 0;   // unweighted B3 integral at its best lambda
  double sigma_max = 0;  // from check_b3
  double lambda_at_sigma_max = 0;
  const Equilibrium* equilibrium = nullptr;  // for lambda(sigma); may be null
  // Margins of *equilibrium already computed (tracker/b3_margin.h); used only
  // when it is the memo of that same equilibrium; null: computed.
  const B3MarginMemo* b3_margins = nullptr;
};
CertificateModel certificate_model(const Equilibrium& equilibrium);
// From checks already made (their b3 required; A3 taken when checked).
CertificateModel certificate_model(const Equilibrium& equilibrium,
                                   const StandingAssumptions& assumptions);

// The reference data: sup and inf of y_ref'/y_ref (B2), and whether its
// membership in Y is proven for all t or only checked on a window
// (model/validity.h; a certificate needs the proof).
struct CertificateReference {
  double sup_ratio = 0, inf_ratio = 0;
  bool in_class = false;
  std::string message;
  bool proven = true;
  std::pair<double, double> checked_window{0.0, std::numeric_limits<double>::infinity()};
  std::string reason;
};
CertificateReference certificate_reference(const ValidityReport& validity);

struct CertificateTradeoff {
  double fraction = 0;         // of the supremum
  double rate = 0;             // L reached
  double log10_overshoot = 0;  // log10 kappa(z0)
  double sigma = 0, M = 0, alpha1 = 0;
};

// A user-fixed analysis parameter outside the range the proof admits.
struct RejectedParameter {
  std::string name;  // "sigma", "M" or "alpha1" (CertificateOptions' field)
  double value = 0;
  std::string rule;  // the range, with the numbers
};

struct Certificate {
  bool valid = false;
  std::vector<RejectedParameter> rejected_parameters;  // also among the reasons
  std::vector<std::string> reasons;  // why not valid (A1, A2, A3, B1, B2, B3, ineq_p12, parameters)
  std::vector<std::string> notes;    // other remarks (e.g. an unattainable overshoot cap)
  double rate = 0;                   // L(y_ref) with the parameters used (def_L(yref))
  double rate_supremum = 0;          // min(beta1, sigma_max, mu1)
  double state_decay_rate = 0;       // L / 4 (thm:Linf)
  struct {
    double observer = 0;   // beta1
    double internal = 0;   // sigma_max
    double reference = 0;  // mu1
  } terms;
  std::string binding;  // "observer" | "internal" | "reference": the smallest term
  struct {
    double p1 = 0, p2 = 0, sigma = 0, lambda = 0, M = 0, alpha1 = 0, alpha2 = 0;
  } parameters;
  double beta = 0, beta2 = 0, K1 = 0, K2 = 0, K1_tilde = 0, mu2 = 0;
  double weighted_b3_integral = 0;  // at (sigma, lambda); < 1 required
  // A proven bound of weighted_b3_integral's quadrature error (Riemann
  // enclosure, model/b3_enclosure.h); the sum must be < 1. Infinite when the
  // functions have no enclosures.
  double b3_quadrature_error_bound = 0;
  int b3_enclosure_cells = 0;
  double margin_lower = 0, margin_upper = 0;            // D* - D_min - sup, D_max - D* + inf
  double overshoot_deviation = 0, log10_overshoot = 0;  // z0 and log10 kappa(z0)
  std::vector<CertificateTradeoff> tradeoff;
  ControllerGains gains;
  // The sharp rate of the error once D stays unsaturated, beside L (filled by
  // certify_scenario; the spectrum is not part of the theorem's constants).
  std::optional<AsymptoticRate> asymptotic_rate;
  double equilibrium_dilution = 0, dilution_min = 0, dilution_max = 0, age_max = 0;
  double written_age_max = 0;      // A as written; age_max is the one in e^{sigma A}
  CertificateReference reference;  // the B2 data the certificate used
};

Certificate compute_certificate(const CertificateModel& model,
                                const CertificateReference& reference, const ControllerGains& gains,
                                const CertificateOptions& options = {});
// Convenience: from the equilibrium (B1, B3 via model/assumptions.h) and a validity report.
Certificate compute_certificate(const Equilibrium& equilibrium, const ValidityReport& validity,
                                const ControllerGains& gains,
                                const CertificateOptions& options = {});

// mu1(y_ref) of (mu1(yref)) (correct form, see the note above).
double reference_rate(double gamma, double equilibrium_dilution, double dilution_min,
                      double dilution_max, double sup_ratio, double inf_ratio);

// L for given analysis parameters, from the constants stored in `c` (beta1,
// beta2, K1, mu1, ...): the formula (def_L(yref)) with the correct mu1.
double certified_rate(const Certificate& c, double sigma, double M, double alpha1);
// log10 kappa(z) of (thm:Linf) for given analysis parameters.
double log10_overshoot(const Certificate& c, double sigma, double M, double alpha1, double alpha2,
                       double z);

// The lambda minimising the weighted B3 integral at sigma (int is convex in lambda).
double best_b3_lambda(const Equilibrium& equilibrium, double sigma);

// One-line and multi-line human summaries.
std::string certificate_summary(const Certificate& c);
// "weighted B3 integral at sigma = 0.3774: 0.73 + proven quadrature error bound 0.061 (2048
// cells) < 1" (when b3_enclosure_cells > 0).
std::string b3_margin_text(const Certificate& c);
std::string certificate_report(const Certificate& c);

}  // namespace yieldtrack
