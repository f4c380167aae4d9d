#include <cmath>
#include <cstdio>
#include <sstream>

#include <yieldtrack/io/certificate_json.h>
#include <yieldtrack/io/loop_json.h>
#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/result_json.h>
#include <yieldtrack/io/table_reference.h>

namespace yieldtrack::io {
namespace {

Json time_or_null(double t) { return std::isfinite(t) ? Json(t) : Json(nullptr); }

// A bracket [lo, hi] of the validity report, an infinite end (not reached) as null.
Json bracket_or_null(std::pair<double, double> b) {
  return {time_or_null(b.first), time_or_null(b.second)};
}

template <class T>
Json optional_number(const std::optional<T>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json plant_to_json(const VerificationResult& r, const Scenario& s) {
  Json p = {{"name", r.run.plant},
            {"equilibrium_dilution", r.plant_dilution},
            {"planning_equilibrium_dilution", r.planning_dilution},
            {"initial_projection", r.initial_projection},
            {"different_from_planning_model", s.plant_model.has_value()},
            {"integrator_steps", r.run.steps},
            {"rejected_steps", r.run.rejected_steps}};
  if (r.run.plant == "characteristics") {
    p["steps_per_age"] =
        resolved_steps_per_unit_age(s.plant.characteristics, s.simulated_model().age_max);
    p["degree"] = s.plant.characteristics.degree;
    p["designed_order"] = s.plant.characteristics.degree + 1;
  } else if (r.run.plant == "galerkin") {
    p["basis"] = s.plant.galerkin.basis;
    p["pairs"] = s.plant.galerkin.pairs;
  } else if (r.run.plant == "upwind") {
    p["cells"] = s.plant.upwind.cells;
    p["cfl"] = s.plant.upwind.cfl;
  }
  p["sampled_data"] = s.controller.sample_period > 0;
  p["sample_period"] = s.controller.sample_period;
  return p;
}

Json galerkin_to_json(const GalerkinDiagnostics& g) {
  Json eigen = Json::array();
  for (const auto& e : g.eigenvalues) {
    eigen.push_back({{"re", e.value.real()}, {"im", e.value.imag()}, {"spurious", e.spurious}});
  }
  return {{"basis", g.basis},
          {"pairs", g.pairs},
          {"residual", g.residual},
          {"residual_relative", g.residual_relative},
          {"eigenvalues", eigen}};
}

}  // namespace

Json reference_to_result_json(const YieldReference& reference) {
  Json out = {{"type", reference.type()}};
  if (const auto* table = dynamic_cast<const TableReference*>(&reference))
    out["fit"] = table_fit_to_json(table->fit());
  return out;
}

Json validity_to_json(const ValidityReport& v) {
  Json violations = Json::array();
  for (auto [a, b] : v.violations) violations.push_back({a, time_or_null(b)});
  return {{"in_class", v.in_class},
          {"sup_ratio", v.sup_ratio},
          {"inf_ratio", v.inf_ratio},
          {"limits", {v.limit_lower, v.limit_upper}},
          {"margin_lower", v.margin_lower},
          {"margin_upper", v.margin_upper},
          {"violations", violations},
          {"t_crit", time_or_null(v.t_crit)},
          {"exhaustive", v.exhaustive},
          {"checked_until", v.checked_until},
          {"proven", v.proven},
          {"checked_window", {v.checked_window.first, time_or_null(v.checked_window.second)}},
          {"reason", v.reason},
          {"message", v.message},
          {"method", v.method},
          {"boxes", v.boxes},
          {"sup_ratio_bracket", bracket_or_null(v.sup_bracket)},
          {"inf_ratio_bracket", bracket_or_null(v.inf_bracket)}};
}

Json metrics_to_json(const TrackingMetrics& m) {
  Json after = Json::array();
  for (auto [t0, value] : m.max_abs_log_error_after) {
    after.push_back({{"after", t0}, {"max_abs_log_error", value}});
  }
  return {{"max_abs_log_error", after},
          {"integral_squared_log_error", m.integral_squared_log_error},
          {"settling_time_1_percent", optional_number(m.settling_time)},
          {"decay_rate", optional_number(m.decay_rate)},
          {"decay_fit",
           {{"points", m.decay_fit_points}, {"from", m.decay_fit_start}, {"to", m.decay_fit_end}}},
          {"last_saturated", m.last_saturated},
          {"saturation_fraction", m.saturation_fraction}};
}

namespace {

// The keys of "series" and the vectors they hold.
constexpr std::pair<const char*, std::vector<double> ClosedLoopResult::*> kSeries[] = {
    {"t", &ClosedLoopResult::t},
    {"y", &ClosedLoopResult::y},
    {"y_ref", &ClosedLoopResult::y_ref},
    {"dilution", &ClosedLoopResult::dilution},
    {"z1", &ClosedLoopResult::z1},
    {"z2", &ClosedLoopResult::z2},
    {"log_error", &ClosedLoopResult::log_error}};

}  // namespace

Json verification_to_json(const VerificationResult& r, const Scenario& s, bool series_values) {
  const ClosedLoopResult& run = r.run;
  Json out;
  out["plant"] = plant_to_json(r, s);
  Json& series = out["series"] = Json::object();
  for (const auto& [key, member] : kSeries)
    series[key] = series_values ? Json(run.*member) : Json::array();
  out["metrics"] = metrics_to_json(r.metrics);
  out["validity"] = validity_to_json(r.validity);
  out["initial_profile"] = {{"a3_ok", r.a3.ok},
                            {"a3_proven", r.a3.proven},
                            {"a3_message", r.a3.message},
                            {"output", r.a3.output},
                            {"minimum", r.a3.minimum}};
  out["reference"] = reference_to_result_json(*s.reference);
  out["units"] = units_to_json(s.model.units);
  out["warnings"] = r.warnings;
  if (r.galerkin) out["galerkin"] = galerkin_to_json(*r.galerkin);
  if (r.comparison) {
    out["compare"] = {{"plants", r.comparison->plants},
                      {"max_relative_difference_y", r.comparison->max_relative_difference_y},
                      {"max_abs_difference_y", r.comparison->max_abs_difference_y},
                      {"at_time", r.comparison->at_time}};
  }
  out["production"] = production_to_json(r.production);
  out["loop"] = loop_to_json(s.controller, s.simulation);
  out["asymptotic_rate"] = asymptotic_rate_to_json(r.asymptotic_rate);
  out["certificate"] = nullptr;
  return out;
}

NumberArrays series_number_arrays(const Json& result, const VerificationResult& r) {
  NumberArrays arrays;
  for (const auto& [key, member] : kSeries)
    arrays.emplace_back(&result.at("series").at(key), &(r.run.*member));
  return arrays;
}

void add_certificate(Json& result, Json certificate) {
  result["certificate"] = std::move(certificate);
}

std::string series_to_csv(const VerificationResult& r) {
  std::ostringstream out;
  out << "t,y,y_ref,dilution,z1,z2,log_error" << (r.galerkin ? ",residual" : "") << "\n";
  char line[512];
  for (std::size_t i = 0; i < r.run.t.size(); ++i) {
    std::snprintf(line, sizeof line, "%.10g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", r.run.t[i],
                  r.run.y[i], r.run.y_ref[i], r.run.dilution[i], r.run.z1[i], r.run.z2[i],
                  r.run.log_error[i]);
    out << line;
    if (r.galerkin) out << "," << r.galerkin->residual[i];
    out << "\n";
  }
  return out.str();
}

}  // namespace yieldtrack::io
