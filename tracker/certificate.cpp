#include <algorithm>
#include <array>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <cstdio>
#include <nlopt.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/certificate.h>

namespace yieldtrack {
namespace {

using std::numbers::sqrt2;

// The factors e^{sigma A} and e^{2 sigma A} of the bounds below, computed once
// per sigma (a search over M at fixed sigma reuses them).
struct SigmaFactors {
  double sigma, e1, e2;
  SigmaFactors(const Certificate& c, double s)
      : sigma(s), e1(std::exp(s * c.age_max)), e2(std::exp(2 * s * c.age_max)) {}
};

double beta_of(const Certificate& c, const SigmaFactors& f, double M) {  // (estimate_Qdot)
  return std::min(c.terms.observer, f.sigma - f.e2 * c.beta2 / M);
}
double beta_of(const Certificate& c, double sigma, double M) {
  return beta_of(c, SigmaFactors(c, sigma), M);
}

// 8 (D_max - D_min) [1/(gamma sqrt K1) + sqrt2 e^{sigma A}/sqrt M], the alpha1 numerator.
double feedback_constant(const Certificate& c, const SigmaFactors& f, double M) {
  return 8 * (c.dilution_max - c.dilution_min) *
         (1 / (c.gains.gamma * std::sqrt(c.K1)) + sqrt2 * f.e1 / std::sqrt(M));
}
double feedback_constant(const Certificate& c, double sigma, double M) {
  return feedback_constant(c, SigmaFactors(c, sigma), M);
}

// kappa_Q, kappa_V = V0 and log10 kappa at (sigma, M, alpha1), z = z0.
struct OvershootTerms {
  double kappa_Q, V0, log10_kappa;
};
OvershootTerms overshoot_terms(const Certificate& c, const SigmaFactors& f, double M, double alpha1,
                               double alpha2, double z) {
  double kappa_psi = std::exp(2 * z) * std::expm1(2 * z);               // (kappa_psi)
  double kappa_Q = (c.K2 + M / 2) * (z + kappa_psi) * (z + kappa_psi);  // (kappa_Q)
  double V0 = z * z + alpha1 * std::sqrt(kappa_Q) + alpha2 * kappa_Q;   // (kappa_V)
  double slope = sqrt2 * f.e1 / (alpha1 * std::sqrt(M)) +
                 1 / (std::sqrt(c.K1) * alpha1);  // (Linf_estimate_V_0)
  double log_kappa = std::log(std::sqrt(V0) + slope * V0) + std::max(0.0, V0 - 1);
  return {kappa_Q, V0, log_kappa / std::log(10.0)};
}

// The analysis parameters (sigma, M, alpha1) as a point; x = (sigma/sigma_max, ln M, ln alpha1).
using Triple = std::array<double, 3>;

struct Selection {
  const Certificate* c;
  const CertificateOptions* options;
  double sigma_max;
  std::array<std::optional<double>, 3> fixed;
  double target = 0;  // fraction mode: the rate to reach; cap mode: log10 cap
  std::vector<int> free;

  Triple full(const std::vector<double>& x) const {
    Triple y{};
    for (int i = 0; i < 3; ++i) {
      if (fixed[i]) y[i] = *fixed[i];
    }
    for (std::size_t k = 0; k < free.size(); ++k) {
      int i = free[k];
      y[i] = i == 0 ? x[k] * sigma_max : std::exp(x[k]);
    }
    return y;
  }
  double rate(const Triple& y) const { return certified_rate(*c, y[0], y[1], y[2]); }
  double overshoot(const Triple& y) const {
    return log10_overshoot(*c, y[0], y[1], y[2], options->alpha2, options->overshoot_deviation);
  }
};

double fraction_objective(const std::vector<double>& x, std::vector<double>&, void* data) {
  auto* s = static_cast<Selection*>(data);
  double v = s->overshoot(s->full(x));
  return std::isfinite(v) ? v : 1e300;
}
double fraction_constraint(const std::vector<double>& x, std::vector<double>&, void* data) {
  auto* s = static_cast<Selection*>(data);
  double r = s->rate(s->full(x));
  return std::isfinite(r) ? s->target - r : 1e300;
}
double cap_objective(const std::vector<double>& x, std::vector<double>&, void* data) {
  auto* s = static_cast<Selection*>(data);
  double r = s->rate(s->full(x));
  return std::isfinite(r) ? r : -1e300;
}
double cap_constraint(const std::vector<double>& x, std::vector<double>&, void* data) {
  auto* s = static_cast<Selection*>(data);
  double v = s->overshoot(s->full(x));
  return std::isfinite(v) ? v - s->target : 1e300;
}

// A feasible point reaching L = f S exactly: beta = T' = (1 + f) S / 2 via M,
// then alpha1 so that the first term of L equals T = f S.
Triple recipe(const Certificate& c, double sigma_max, double f) {
  double S = c.rate_supremum, T = f * S, Tp = 0.5 * (1 + f) * S;
  double sigma = 0.5 * (Tp + sigma_max);
  double M = std::exp(2 * sigma * c.age_max) * c.beta2 / (sigma - Tp);
  double alpha1 = feedback_constant(c, sigma, M) / (Tp - T);
  return {sigma, M, alpha1};
}

std::vector<double> to_free(const Selection& s, const Triple& y) {
  std::vector<double> x;
  for (int i : s.free) x.push_back(i == 0 ? y[0] / s.sigma_max : std::log(y[i]));
  return x;
}

// Runs COBYLA from `start`; returns the optimum if it satisfies the constraint, else start.
Triple run_selection(Selection& s, const Triple& start, bool cap_mode) {
  if (s.free.empty()) return start;
  int n = static_cast<int>(s.free.size());
  nlopt::opt opt(nlopt::LN_COBYLA, n);
  std::vector<double> lo, hi;
  for (int i : s.free) {
    lo.push_back(i == 0 ? 1e-6 : std::log(1e-8));
    hi.push_back(i == 0 ? 1 - 1e-6 : std::log(1e15));
  }
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  if (cap_mode) {
    opt.set_max_objective(cap_objective, &s);
    opt.add_inequality_constraint(cap_constraint, &s, 1e-10);
  } else {
    opt.set_min_objective(fraction_objective, &s);
    opt.add_inequality_constraint(fraction_constraint, &s, 1e-12);
  }
  opt.set_xtol_rel(1e-9);
  opt.set_maxeval(3000);
  std::vector<double> x = to_free(s, start);
  for (int k = 0; k < n; ++k) x[k] = std::clamp(x[k], lo[k], hi[k]);
  double value = 0;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
  } catch (const std::invalid_argument&) {
    return start;
  }
  Triple y = s.full(x);
  bool ok = cap_mode ? s.overshoot(y) <= s.target + 1e-8 : s.rate(y) >= s.target * (1 - 1e-9);
  bool better = cap_mode ? s.rate(y) >= s.rate(start) : s.overshoot(y) <= s.overshoot(start);
  return ok && better ? y : start;
}

// The fraction mode with sigma, M and alpha1 all free, in two variables. At
// fixed (sigma, M) the rate reaches T = target exactly for alpha1 >= alpha1*
// = F(sigma, M) / (beta - T) (F the alpha1 numerator), and ln kappa increases
// with alpha1 wherever V0 > 1 and alpha1 sqrt(kappa_Q) >= 1: there
// d ln kappa / d alpha1 > sqrt(kappa_Q) - 1/alpha1, as V0 = z^2 + alpha1
// sqrt(kappa_Q) + alpha2 kappa_Q grows with alpha1 and the slope term of
// (Linf_estimate_V_0) falls by less. Where both hold at alpha1*, alpha1* is the
// best alpha1, and the smallest overshoot is a minimum over (sigma, ln M),
// found by a Brent search in ln M inside a Brent search in sigma, within the
// bounds COBYLA uses. Returns nothing (the caller runs COBYLA in three
// variables) if the condition fails at any point the searches evaluate.
class ReducedSelection {
 public:
  explicit ReducedSelection(const Selection& s) : s_(s) {}

  std::optional<Triple> run() {
    const double sigma_lo = std::max(1e-6, s_.target / s_.sigma_max) * s_.sigma_max;
    const double sigma_hi = (1 - 1e-6) * s_.sigma_max;
    if (!(sigma_lo < sigma_hi)) return std::nullopt;
    // Brent returns the best sigma it evaluated; its ln M is kept, not searched again.
    struct Best {
      double sigma, log_M, value = kInfeasible;
    } best{};
    auto outer = [&](double sigma) {
      const auto [log_M, value] = best_over_M(sigma);
      if (value < best.value) best = {sigma, log_M, value};
      return value;
    };
    boost::math::tools::brent_find_minima(outer, sigma_lo, sigma_hi, kBits);
    if (!reducible_ || !(best.value < kInfeasible)) return std::nullopt;
    const double M = std::exp(best.log_M);
    return Triple{best.sigma, M, least_alpha1(SigmaFactors(*s_.c, best.sigma), M)};
  }

 private:
  static constexpr double kInfeasible = 1e300;
  static constexpr int kBits = 20;  // about 1e-6 in sigma and ln M: kappa to ~1e-12
  static constexpr double kLargest = 1e15, kSmallest = 1e-8;  // COBYLA's bounds on M, alpha1

  double least_alpha1(const SigmaFactors& f, double M) const {
    return feedback_constant(*s_.c, f, M) / (beta_of(*s_.c, f, M) - s_.target);
  }
  // The best ln M at this sigma and the overshoot there. beta = min(beta1,
  // sigma - e^{2 sigma A} beta2 / M) has a kink where its second term reaches
  // beta1, at M_kink = e^{2 sigma A} beta2 / (sigma - beta1), and so has the
  // overshoot; on each side it is smooth. Where the overshoot rises on both
  // sides of the kink, the kink is the minimum (the overshoot being unimodal
  // in ln M, as the search assumes everywhere), exactly; otherwise Brent's
  // method runs on the side where it falls (a smooth function there, where a
  // search across the kink falls back to golden sections).
  std::pair<double, double> best_over_M(double sigma) {
    const SigmaFactors f(*s_.c, sigma);
    // The M where sigma - e^{2 sigma A} beta2 / M equals b (for b < sigma).
    auto M_reaching = [&](double b) { return f.e2 * s_.c->beta2 / (sigma - b); };
    // beta > T needs M > M_reaching(T)
    const double M_lo = M_reaching(s_.target) * (1 + 1e-9);
    double lo = std::log(std::max(M_lo, kSmallest)), hi = std::log(kLargest);
    if (!(sigma > s_.target) || !(lo < hi)) return {hi, kInfeasible};
    auto inner = [&](double log_M) { return overshoot(f, std::exp(log_M)); };
    const double beta1 = s_.c->terms.observer;
    const double kink = sigma > beta1 ? std::log(M_reaching(beta1)) : hi;
    if (kink > lo && kink < hi) {
      const double step = 1e-7 * std::max(1.0, std::abs(kink)), at_kink = inner(kink);
      const double below = inner(kink - step), above = inner(kink + step);
      if (at_kink <= below && at_kink <= above) return {kink, at_kink};
      (above < at_kink ? lo : hi) = kink;
    }
    return boost::math::tools::brent_find_minima(inner, lo, hi, kBits);
  }
  double overshoot(const SigmaFactors& f, double M) {
    if (!(beta_of(*s_.c, f, M) > s_.target)) return kInfeasible;
    const double alpha1 = least_alpha1(f, M);
    if (!(alpha1 <= kLargest)) return kInfeasible;
    const OvershootTerms t =
        overshoot_terms(*s_.c, f, M, alpha1, s_.options->alpha2, s_.options->overshoot_deviation);
    if (!(alpha1 >= kSmallest && t.V0 > 1 && alpha1 * std::sqrt(t.kappa_Q) >= 1))
      reducible_ = false;
    return std::isfinite(t.log10_kappa) ? t.log10_kappa : kInfeasible;
  }

  const Selection& s_;
  bool reducible_ = true;
};

void check_assumptions(Certificate& c, const CertificateModel& model,
                       const CertificateReference& reference, const ObserverOptimum& observer) {
  if (!model.a1) c.reasons.push_back(model.a1_message);
  if (!model.a2) c.reasons.push_back(model.a2_message);
  if (!model.a3) c.reasons.push_back(model.a3_message);
  if (!model.b1) {
    c.reasons.push_back("B1 fails: D* = " + format_number(model.equilibrium_dilution) +
                        " is not inside (D_min, D_max) = (" + format_number(model.dilution_min) +
                        ", " + format_number(model.dilution_max) + ")");
  }
  if (!reference.proven) {
    c.reasons.push_back("B2 not proven: " + reference.reason);
  } else if (!reference.in_class || c.margin_lower <= 0 || c.margin_upper <= 0) {
    c.reasons.push_back(
        "B2 fails: the reference is not in the class Y (sup y'/y = " +
        format_number(reference.sup_ratio) + ", inf y'/y = " + format_number(reference.inf_ratio) +
        ", margins " + format_number(c.margin_lower) + ", " + format_number(c.margin_upper) +
        " must be > 0)" + (reference.message.empty() ? "" : ": " + reference.message));
  }
  if (!model.b3 || !(model.sigma_max > 0)) {
    c.reasons.push_back("B3 fails: " + (model.b3_message.empty()
                                            ? "no lambda makes the B3 integral < 1"
                                            : model.b3_message));
  }
  if (!observer.feasible) c.reasons.push_back("(ineq_p12) fails: " + observer.message);
  if (!(c.gains.gamma > 0)) {
    c.reasons.push_back("the control gain gamma = " + format_number(c.gains.gamma) +
                        " must be positive");
  }
}

std::string binding_term(const Certificate& c) {
  double m = std::min({c.terms.observer, c.terms.internal, c.terms.reference});
  if (c.terms.reference == m) return "reference";
  if (c.terms.observer == m) return "observer";
  return "internal";
}

// Checks user-fixed parameters against the lower bounds of the proof.
// A chosen parameter outside the proof's range is a reason; a fixed one is
// also a rejected parameter (bad input for the front ends).
void reject(Certificate& c, const std::optional<double>& fixed, const char* name, double value,
            const std::string& rule) {
  c.reasons.push_back(std::string(name) + " = " + format_number(value) + " " + rule);
  if (fixed) c.rejected_parameters.push_back({name, value, rule});
}

void check_parameters(Certificate& c, const Triple& y, double sigma_max,
                      const CertificateOptions& options) {
  if (!(y[0] > 0 && y[0] < sigma_max)) {
    reject(c, options.sigma, "sigma", y[0],
           "must be in (0, sigma_max) = (0, " + format_number(sigma_max) +
               ") to satisfy the weighted B3 inequality");
    return;
  }
  double m_min = std::exp(2 * y[0] * c.age_max) * c.beta2 / y[0];
  if (!(y[1] > m_min)) {
    reject(c, options.M, "M", y[1],
           "must exceed e^{2 sigma A} beta2 / sigma = " + format_number(m_min));
    return;
  }
  double a_min = feedback_constant(c, y[0], y[1]) / beta_of(c, y[0], y[1]);
  if (!(y[2] > a_min)) {
    reject(c, options.alpha1, "alpha1", y[2],
           "must exceed " + format_number(a_min) +
               " (8 (D_max - D_min)/beta [1/(gamma sqrt K1) + sqrt2 e^{sigma A}/sqrt M])");
  }
}

// Chooses (sigma, M, alpha1) and fills the trade-off table.
Triple choose_parameters(Certificate& c, const CertificateModel& model,
                         const CertificateOptions& options) {
  Selection s{&c, &options, model.sigma_max, {options.sigma, options.M, options.alpha1}, 0, {}};
  for (int i = 0; i < 3; ++i) {
    if (!s.fixed[i]) s.free.push_back(i);
  }
  auto with_fixed = [&](Triple y) {
    for (int i = 0; i < 3; ++i) {
      if (s.fixed[i]) y[i] = *s.fixed[i];
    }
    return y;
  };
  auto at_fraction = [&](double f) {
    s.target = f * c.rate_supremum;
    if (s.free.size() == 3) {
      auto reduced = ReducedSelection(s).run();
      if (reduced && s.rate(*reduced) >= s.target * (1 - 1e-9)) return *reduced;
    }
    return run_selection(s, with_fixed(recipe(c, model.sigma_max, f)), false);
  };
  std::optional<Triple> at_target;  // the target fraction is usually a row of the table
  for (double f : options.tradeoff_fractions) {
    if (!(f > 0 && f < 1)) continue;
    Triple y = at_fraction(f);
    c.tradeoff.push_back({f, s.rate(y), s.overshoot(y), y[0], y[1], y[2]});
    if (f == options.target_fraction) at_target = y;
  }
  s.target = options.target_fraction * c.rate_supremum;
  Triple chosen = at_target ? *at_target : at_fraction(options.target_fraction);
  if (options.log10_overshoot_cap) {
    double cap = *options.log10_overshoot_cap;
    const CertificateTradeoff* start = nullptr;
    for (const auto& row : c.tradeoff) {
      if (row.log10_overshoot <= cap && (!start || row.rate > start->rate)) start = &row;
    }
    if (start) {
      s.target = cap;
      chosen = run_selection(s, {start->sigma, start->M, start->alpha1}, true);
    } else {
      c.notes.push_back("the overshoot cap log10 kappa <= " + format_number(cap) +
                        " is not attainable (smallest found: " +
                        format_number(c.tradeoff.empty() ? s.overshoot(chosen)
                                                         : c.tradeoff.front().log10_overshoot) +
                        "); using target_fraction " + format_number(options.target_fraction));
    }
  }
  return chosen;
}

}  // namespace

double reference_rate(double gamma, double equilibrium_dilution, double dilution_min,
                      double dilution_max, double sup_ratio, double inf_ratio) {
  // (mu1(yref)) -- NOT (def_L(yref)), which swaps inf and sup (docs/equations.md, item 4).
  double lower = equilibrium_dilution - dilution_min - sup_ratio;
  double upper = dilution_max - equilibrium_dilution + inf_ratio;
  return std::min(2.0, gamma) * std::min({1.0, lower, upper});
}

double certified_rate(const Certificate& c, double sigma, double M, double alpha1) {
  double first = beta_of(c, sigma, M) - feedback_constant(c, sigma, M) / alpha1;
  return std::min(first, c.terms.reference);
}

double log10_overshoot(const Certificate& c, double sigma, double M, double alpha1, double alpha2,
                       double z) {
  return overshoot_terms(c, SigmaFactors(c, sigma), M, alpha1, alpha2, z).log10_kappa;
}

double best_b3_lambda(const Equilibrium& equilibrium, double sigma) {
  return minimise_b3(equilibrium, sigma).lambda;
}

void validate(const CertificateOptions& o) {
  const auto positive = [](const char* field, double value) {
    if (!(value > 0) || !std::isfinite(value))
      throw InputError(field, format_number(value), "must be a positive finite number");
  };
  if (!(o.target_fraction > 0 && o.target_fraction < 1))
    throw InputError("target_fraction", format_number(o.target_fraction), "must be in (0, 1)");
  if (o.log10_overshoot_cap && !std::isfinite(*o.log10_overshoot_cap))
    throw InputError("overshoot_cap", format_number(*o.log10_overshoot_cap), "must be finite");
  positive("overshoot_deviation", o.overshoot_deviation);
  positive("alpha2", o.alpha2);
  for (const auto& [field, value] :
       {std::pair{"sigma", o.sigma}, std::pair{"M", o.M}, std::pair{"alpha1", o.alpha1}})
    if (value) positive(field, *value);
  for (const auto& [field, value] : {std::pair{"p1", o.p1}, std::pair{"p2", o.p2}})
    if (value && !std::isfinite(*value))
      throw InputError(field, format_number(*value), "must be finite");
}

CertificateModel certificate_model(const Equilibrium& equilibrium) {
  const AgeModel& model = equilibrium.model();
  AssumptionSubject subject;
  subject.equilibrium = &equilibrium;
  subject.dilution_min = model.dilution_min;
  subject.dilution_max = model.dilution_max;
  return certificate_model(equilibrium, check_standing_assumptions(subject));
}

CertificateModel certificate_model(const Equilibrium& equilibrium,
                                   const StandingAssumptions& assumptions) {
  if (!assumptions.b3) throw std::invalid_argument("certificate_model: B3 was not checked");
  CertificateModel m;
  m.equilibrium_dilution = equilibrium.dilution();
  m.dilution_min = assumptions.dilution_min;
  m.dilution_max = assumptions.dilution_max;
  m.age_max = equilibrium.model().age_max;
  m.written_age_max = equilibrium.model().written_age_max();
  m.a1 = assumptions.a1.ok && assumptions.a1.proven;
  m.a1_message = assumptions.a1.message;
  m.a2 = assumptions.a2.ok;
  m.a2_message = assumptions.a2.message;
  m.b1 = assumptions.b1.ok;
  if (assumptions.a3) {
    m.a3 = assumptions.a3->ok && assumptions.a3->proven;
    m.a3_message = assumptions.a3->message;
  }
  const B3Check& b3 = *assumptions.b3;
  m.b3 = b3.ok;
  m.b3_message = b3.message;
  m.b3_value = b3.value;
  m.sigma_max = b3.sigma_max;
  m.lambda_at_sigma_max = b3.lambda_at_sigma_max;
  m.equilibrium = &equilibrium;
  return m;
}

CertificateReference certificate_reference(const ValidityReport& validity) {
  return {validity.sup_ratio, validity.inf_ratio,      validity.in_class, validity.message,
          validity.proven,    validity.checked_window, validity.reason};
}

namespace {

B3Margin margin_at(const CertificateModel& model, double sigma) {
  if (!model.equilibrium) return {};
  if (model.b3_margins && &model.b3_margins->equilibrium() == model.equilibrium)
    return model.b3_margins->at(sigma);
  return b3_margin(*model.equilibrium, sigma);
}

}  // namespace

Certificate compute_certificate(const CertificateModel& model,
                                const CertificateReference& reference, const ControllerGains& gains,
                                const CertificateOptions& options) {
  validate(options);
  Certificate c;
  c.gains = gains;
  c.equilibrium_dilution = model.equilibrium_dilution;
  c.dilution_min = model.dilution_min;
  c.dilution_max = model.dilution_max;
  c.age_max = model.age_max;
  c.written_age_max = model.written_age_max > 0 ? model.written_age_max : model.age_max;
  c.reference = reference;
  c.margin_lower = model.equilibrium_dilution - model.dilution_min - reference.sup_ratio;
  c.margin_upper = model.dilution_max - model.equilibrium_dilution + reference.inf_ratio;
  c.mu2 = 8 * (model.dilution_max - model.dilution_min) / gains.gamma;

  ObserverOptimum observer;
  if (options.p1 || options.p2) {
    ObserverAnalysis a =
        analyse_observer(gains.l1, gains.l2, options.p1.value_or(0), options.p2.value_or(0));
    observer.feasible = a.feasible;
    observer.best = a;
    if (!a.feasible) {
      observer.message = "the given (p1, p2) = (" + format_number(a.p1) + ", " +
                         format_number(a.p2) + ") violate it for l = (" + format_number(gains.l1) +
                         ", " + format_number(gains.l2) + ")";
    }
  } else {
    observer = optimise_observer(gains.l1, gains.l2, options.observer);
  }
  const ObserverAnalysis& ob = observer.best;
  if (observer.feasible) {
    c.parameters.p1 = ob.p1;
    c.parameters.p2 = ob.p2;
    c.K1 = ob.K1;
    c.K2 = ob.K2;
    c.K1_tilde = ob.K1_tilde;
    c.beta2 = ob.beta2;
    c.terms.observer = ob.beta1;
  }
  c.terms.internal = model.b3 ? model.sigma_max : 0.0;
  c.terms.reference = reference_rate(gains.gamma, model.equilibrium_dilution, model.dilution_min,
                                     model.dilution_max, reference.sup_ratio, reference.inf_ratio);
  c.rate_supremum = std::min({c.terms.observer, c.terms.internal, c.terms.reference});
  c.binding = binding_term(c);
  c.overshoot_deviation = options.overshoot_deviation;
  c.parameters.alpha2 = options.alpha2;

  check_assumptions(c, model, reference, observer);
  if (!c.reasons.empty()) return c;  // the parameters cannot be chosen

  Triple y = choose_parameters(c, model, options);
  // The weighted B3 integral plus the proven bound of its quadrature error
  // must stay below 1 at sigma: when it does not, a free sigma is chosen again
  // below a lower cap.
  B3Margin margin = margin_at(model, y[0]);
  for (double cap : {0.999, 0.99, 0.9, 0.5}) {
    if (margin.holds() || options.sigma || !model.equilibrium) break;
    CertificateModel capped = model;
    capped.sigma_max = cap * model.sigma_max;
    c.tradeoff.clear();
    y = choose_parameters(c, capped, options);
    margin = margin_at(model, y[0]);
  }
  check_parameters(c, y, model.sigma_max, options);
  c.parameters.sigma = y[0];
  c.parameters.M = y[1];
  c.parameters.alpha1 = y[2];
  c.beta = beta_of(c, y[0], y[1]);
  c.rate = certified_rate(c, y[0], y[1], y[2]);
  c.state_decay_rate = c.rate / 4;
  c.log10_overshoot =
      log10_overshoot(c, y[0], y[1], y[2], options.alpha2, options.overshoot_deviation);
  if (model.equilibrium) {
    c.parameters.lambda = margin.lambda;
    c.weighted_b3_integral = margin.value;
    c.b3_quadrature_error_bound = margin.error_bound;
    c.b3_enclosure_cells = margin.cells;
    if (!(c.weighted_b3_integral < 1)) {
      c.reasons.push_back("the weighted B3 integral at sigma = " + format_number(y[0]) + " is " +
                          format_number(c.weighted_b3_integral) + " >= 1");
    } else if (!margin.holds()) {
      c.reasons.push_back("the weighted B3 integral at sigma = " + format_number(y[0]) + " is " +
                          format_number(margin.value) + " with a proven quadrature error bound " +
                          format_number(margin.error_bound) + " (" + std::to_string(margin.cells) +
                          " cells): it may reach 1; choose a smaller sigma");
    }
  } else {
    c.parameters.lambda = model.lambda_at_sigma_max;
    c.notes.push_back("lambda is the one at sigma_max (no equilibrium given)");
  }
  if (!(c.rate > 0)) c.reasons.push_back("the certified rate is not positive");
  c.valid = c.reasons.empty();
  return c;
}

Certificate compute_certificate(const Equilibrium& equilibrium, const ValidityReport& validity,
                                const ControllerGains& gains, const CertificateOptions& options) {
  return compute_certificate(certificate_model(equilibrium), certificate_reference(validity), gains,
                             options);
}

std::string certificate_summary(const Certificate& c) {
  std::ostringstream out;
  out << "certificate " << (c.valid ? "VALID" : "NOT VALID") << ": L = " << c.rate << " (supremum "
      << c.rate_supremum << ", binding " << c.binding << ")";
  return out.str();
}

std::string b3_margin_text(const Certificate& c) {
  char line[256];
  std::snprintf(line, sizeof line,
                "weighted B3 integral at sigma = %.4f: %.10g + proven quadrature error bound %.3g "
                "(%d cells) %s 1",
                c.parameters.sigma, c.weighted_b3_integral, c.b3_quadrature_error_bound,
                c.b3_enclosure_cells,
                c.weighted_b3_integral + c.b3_quadrature_error_bound < 1 ? "<" : ">=");
  return line;
}

std::string certificate_report(const Certificate& c) {
  std::ostringstream out;
  char line[256];
  out << "Certificate of Theorem 1: " << (c.valid ? "VALID" : "NOT VALID") << "\n";
  for (const auto& r : c.reasons) out << "  reason: " << r << "\n";
  for (const auto& n : c.notes) out << "  note: " << n << "\n";
  std::snprintf(line, sizeof line,
                "  terms: observer beta1 = %.4f, internal sigma_max = %.4f, reference mu1 = %.4f"
                " -> binding: %s\n",
                c.terms.observer, c.terms.internal, c.terms.reference, c.binding.c_str());
  out << line;
  std::snprintf(line, sizeof line, "  supremum rate min(beta1, sigma_max, mu1) = %.4f\n",
                c.rate_supremum);
  out << line;
  if (c.parameters.M > 0) {
    std::snprintf(line, sizeof line,
                  "  guaranteed rate L = %.4f: V <= e^{-L t/2} V0 e^{max(0,V0-1)}, state bound "
                  "decays like e^{-%.4f t}\n",
                  c.rate, c.state_decay_rate);
    out << line;
    std::snprintf(line, sizeof line,
                  "  parameters: p1 = %.4f, p2 = %.4f, sigma = %.4f, lambda = %.4f, M = %.4g, "
                  "alpha1 = %.4g, alpha2 = %.4g\n",
                  c.parameters.p1, c.parameters.p2, c.parameters.sigma, c.parameters.lambda,
                  c.parameters.M, c.parameters.alpha1, c.parameters.alpha2);
    out << line;
    if (c.b3_enclosure_cells > 0) out << "  " << b3_margin_text(c) << "\n";
    std::snprintf(line, sizeof line, "  overshoot: log10 kappa(%.3g) = %.4g\n",
                  c.overshoot_deviation, c.log10_overshoot);
    out << line;
  }
  if (c.asymptotic_rate) {
    out << "  " << asymptotic_rate_summary(*c.asymptotic_rate)
        << ": the exact rate of ln(y/y_ref) once D stays unsaturated\n";
  }
  if (!c.tradeoff.empty()) {
    out << "  rate vs overshoot (kappa at z0 = " << c.overshoot_deviation << "):\n";
    out << "    fraction      rate  log10 kappa     sigma           M      alpha1\n";
    for (const auto& row : c.tradeoff) {
      std::snprintf(line, sizeof line, "    %8.2f  %8.4f  %11.4g  %8.4f  %10.4g  %10.4g\n",
                    row.fraction, row.rate, row.log10_overshoot, row.sigma, row.M, row.alpha1);
      out << line;
    }
  }
  return out.str();
}

}  // namespace yieldtrack
