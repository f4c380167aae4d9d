#include <cmath>

#include <yieldtrack/io/certificate_json.h>

namespace yieldtrack::io {
namespace {

Json number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json inequality_to_json(const InequalityCheck& check) {
  return {{"violations", check.violations},
          {"worst_excess", number(check.worst)},
          {"worst_time", number(check.worst_time)}};
}

// The B2 data of a certificate, with the keys of the validity JSON.
Json reference_validity_to_json(const CertificateReference& r) {
  return {{"in_class", r.in_class},
          {"proven", r.proven},
          {"checked_window", {r.checked_window.first, number(r.checked_window.second)}},
          {"reason", r.reason}};
}

}  // namespace

Json gains_to_json(const ControllerGains& gains) {
  return {{"gamma", gains.gamma}, {"l1", gains.l1}, {"l2", gains.l2}};
}

Json asymptotic_rate_to_json(const AsymptoticRate& r) {
  return {{"value", number(r.value)},
          {"limited_by", r.limited_by},
          {"spectral_gap", r.spectral_gap ? number(*r.spectral_gap) : Json(nullptr)},
          {"controller_rate", number(r.controller_rate)},
          {"sample_period", r.sample_period},
          {"note", r.note}};
}

Json certificate_to_json(const Certificate& c) {
  Json tradeoff = Json::array();
  for (const auto& row : c.tradeoff) {
    tradeoff.push_back({{"fraction", row.fraction},
                        {"rate", number(row.rate)},
                        {"log10_kappa", number(row.log10_overshoot)},
                        {"sigma", number(row.sigma)},
                        {"M", number(row.M)},
                        {"alpha1", number(row.alpha1)}});
  }
  return {
      {"valid", c.valid},
      {"reasons", c.reasons},
      {"notes", c.notes},
      {"rate", number(c.rate)},
      {"rate_supremum", number(c.rate_supremum)},
      {"state_decay_rate", number(c.state_decay_rate)},
      {"terms",
       {{"observer", number(c.terms.observer)},
        {"internal", number(c.terms.internal)},
        {"reference", number(c.terms.reference)}}},
      {"binding", c.binding},
      {"parameters",
       {{"p1", number(c.parameters.p1)},
        {"p2", number(c.parameters.p2)},
        {"sigma", number(c.parameters.sigma)},
        {"lambda", number(c.parameters.lambda)},
        {"M", number(c.parameters.M)},
        {"alpha1", number(c.parameters.alpha1)},
        {"alpha2", number(c.parameters.alpha2)}}},
      {"constants",
       {{"beta", number(c.beta)},
        {"beta1", number(c.terms.observer)},
        {"beta2", number(c.beta2)},
        {"K1", number(c.K1)},
        {"K2", number(c.K2)},
        {"K1_tilde", number(c.K1_tilde)},
        {"sigma_max", number(c.terms.internal)},
        {"mu1", number(c.terms.reference)},
        {"mu2", number(c.mu2)},
        {"weighted_b3_integral", number(c.weighted_b3_integral)},
        {"b3_integral", number(c.weighted_b3_integral)},
        {"b3_quadrature_error_bound", number(c.b3_quadrature_error_bound)},
        {"b3_enclosure_cells", c.b3_enclosure_cells},
        {"margin_lower", number(c.margin_lower)},
        {"margin_upper", number(c.margin_upper)}}},
      {"overshoot",
       {{"deviation", number(c.overshoot_deviation)}, {"log10_kappa", number(c.log10_overshoot)}}},
      {"tradeoff", tradeoff},
      {"gains", gains_to_json(c.gains)},
      {"validity", reference_validity_to_json(c.reference)},
      {"asymptotic_rate",
       c.asymptotic_rate ? asymptotic_rate_to_json(*c.asymptotic_rate) : Json(nullptr)},
      {"model",
       {{"equilibrium_dilution", number(c.equilibrium_dilution)},
        {"dilution_bounds", {c.dilution_min, c.dilution_max}},
        {"age_max", number(c.written_age_max)},
        {"effective_age_max", number(c.age_max)}}},
      {"note_on_paper",
       "mu1 uses the margins D*-D_min-sup(y'/y) and D_max-D*+inf(y'/y) (mu1(yref)); "
       "the paper's (def_L(yref)) swaps inf and sup"}};
}

Json lyapunov_check_to_json(const LyapunovCheck& check, bool series) {
  Json j = {{"ok", check.ok},
            {"message", check.message},
            {"V0", number(check.V0)},
            {"rate", number(check.rate)},
            {"guaranteed_V_decay", number(check.guaranteed_V_decay)},
            {"observed_V_decay",
             check.observed_V_decay ? number(*check.observed_V_decay) : Json(nullptr)},
            {"guaranteed_state_decay", number(check.guaranteed_state_decay)},
            {"observed_state_decay",
             check.observed_state_decay ? number(*check.observed_state_decay) : Json(nullptr)},
            {"max_log10_ratio_V_GES", number(check.max_log10_ratio_ges)},
            {"max_ratio_comparison", number(check.max_ratio_comparison)},
            {"V_GES", inequality_to_json(check.ges)},
            {"comparison", inequality_to_json(check.comparison)},
            {"observer_lemma", inequality_to_json(check.observer)},
            {"scalar_lemma", inequality_to_json(check.scalar)},
            {"internal_W", inequality_to_json(check.internal)},
            {"samples", check.t.size()}};
  if (series) {
    j["series"] = {{"t", check.t},     {"V", check.V},         {"Q", check.Q}, {"J", check.J},
                   {"eta", check.eta}, {"delta", check.delta}, {"W", check.W}, {"C", check.C}};
  }
  return j;
}

Json tuning_to_json(const TuningResult& r) {
  auto point = [](const ControllerGains& g, double objective, const Certificate& c) {
    return Json{{"gains", gains_to_json(g)}, {"objective", number(objective)},
                {"rate", number(c.rate)},    {"rate_supremum", number(c.rate_supremum)},
                {"binding", c.binding},      {"valid", c.valid}};
  };
  return {{"objective", r.objective},
          {"direction", r.maximise ? "maximise" : "minimise"},
          {"algorithm", r.algorithm},
          {"evaluations", r.evaluations},
          {"stop_reason", r.stop_reason},
          {"warnings", r.warnings},
          {"initial", point(r.initial, r.initial_objective, r.initial_certificate)},
          {"tuned", point(r.best, r.best_objective, r.best_certificate)},
          {"certificate", certificate_to_json(r.best_certificate)}};
}

}  // namespace yieldtrack::io
