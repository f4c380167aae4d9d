#include <cmath>
#include <cstdio>
#include <sstream>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/report/summary.h>

namespace yieldtrack::report {
namespace {

std::string num(double value, int digits = 4) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

std::string plan_sentence(const PlanOutcome& plan) {
  std::ostringstream out;
  if (plan.kind == "transition") {
    out << "A transition y_ref: " << num(plan.from) << " -> " << num(plan.to) << " over "
        << num(plan.horizon) << " time units";
  } else {
    out << "A periodic y_ref with period " << num(plan.horizon);
  }
  out << ", objective `" << plan.objective << "` = " << num(plan.objective_value, 6);
  if (plan.objective_steady_state) {
    out << " (best steady state: " << num(*plan.objective_steady_state, 6) << ")";
  }
  out << "; Ipopt " << plan.solver_status << " after " << plan.iterations << " iterations in "
      << num(plan.seconds, 3) << " s.";
  return out.str();
}

std::string class_sentence(const PlanOutcome& plan) {
  std::ostringstream out;
  out << (plan.in_class ? "It is in the validity class Y" : "It is NOT in the validity class Y")
      << ": y_ref'/y_ref ranges over [" << num(plan.inf_ratio) << ", " << num(plan.sup_ratio)
      << "] inside the limits (" << num(plan.lower_limit) << ", " << num(plan.upper_limit)
      << "), margin " << num(plan.margin) << ".";
  return out.str();
}

std::string binding_words(const std::string& binding) {
  if (binding == "observer") return "the observer (beta1)";
  if (binding == "internal") return "the internal dynamics (sigma)";
  if (binding == "reference") return "the reference margin (mu1)";
  return binding.empty() ? "unknown" : binding;
}

std::string certificate_sentence(const Certificate& c) {
  std::ostringstream out;
  if (!c.valid) {
    out << "No certificate: ";
    for (std::size_t i = 0; i < c.reasons.size(); ++i) out << (i ? "; " : "") << c.reasons[i];
    out << ".";
    return out.str();
  }
  out << "Certified rate L(y_ref) = " << num(c.rate) << " (supremum " << num(c.rate_supremum)
      << "; the state bound decays like e^{-" << num(c.state_decay_rate) << " t}), limited by "
      << binding_words(c.binding) << ": beta1 = " << num(c.terms.observer)
      << ", sigma_max = " << num(c.terms.internal) << ", mu1 = " << num(c.terms.reference)
      << "; overshoot kappa(z0) = 10^" << std::lround(c.log10_overshoot) << ".";
  return out.str();
}

std::string plant_row(const PlantOutcome& p) {
  std::ostringstream out;
  out << "| " << p.plant << " | " << num(p.final_abs_error, 3) << " | " << num(p.max_abs_error, 3)
      << " | " << (p.settling_time ? num(*p.settling_time) : "not settled") << " | "
      << (p.observed_decay ? num(*p.observed_decay) : "-") << " | "
      << num(100.0 * p.saturation_fraction, 3) << " % | "
      << (p.mean_residual ? num(*p.mean_residual, 3) : "-") << " |";
  return out.str();
}

template <class T>
nlohmann::json optional_json(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json plan_json(const PlanOutcome& p) {
  return {{"kind", p.kind},
          {"objective", p.objective},
          {"horizon", p.horizon},
          {"from", p.from},
          {"to", p.to},
          {"objective_value", p.objective_value},
          {"objective_steady_state", optional_json(p.objective_steady_state)},
          {"margin", p.margin},
          {"sup_ratio", p.sup_ratio},
          {"inf_ratio", p.inf_ratio},
          {"class_limits", {p.lower_limit, p.upper_limit}},
          {"in_class", p.in_class},
          {"solver",
           {{"status", p.solver_status}, {"iterations", p.iterations}, {"seconds", p.seconds}}},
          {"message", p.message},
          {"robust", p.robust.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.robust)}};
}

nlohmann::json certificate_json(const Certificate& c) {
  return {{"valid", c.valid},
          {"rate", c.rate},
          {"rate_supremum", c.rate_supremum},
          {"state_decay_rate", c.state_decay_rate},
          {"binding", c.binding},
          {"terms",
           {{"observer", c.terms.observer},
            {"internal", c.terms.internal},
            {"reference", c.terms.reference}}},
          {"log10_overshoot", c.log10_overshoot},
          {"reasons", c.reasons}};
}

nlohmann::json plant_json(const PlantOutcome& p) {
  return {{"plant", p.plant},
          {"horizon", p.horizon},
          {"final_abs_log_error", p.final_abs_error},
          {"max_abs_log_error", p.max_abs_error},
          {"settling_time", optional_json(p.settling_time)},
          {"observed_decay_rate", optional_json(p.observed_decay)},
          {"saturation_fraction", p.saturation_fraction},
          {"mean_residual", optional_json(p.mean_residual)},
          {"warnings", p.warnings}};
}

}  // namespace

std::string summary_markdown(const SummaryInput& input) {
  std::ostringstream out;
  out << "# " << input.title << "\n\n";
  if (!input.source.empty()) out << "Input: `" << input.source << "`.\n\n";
  if (const std::string units = units_line(input.units); !units.empty())
    out << "Model " << units << ".\n\n";
  out << "## What was planned\n\n";
  if (input.plan) {
    out << plan_sentence(*input.plan) << " " << class_sentence(*input.plan) << "\n\n";
    if (!input.plan->message.empty()) out << "Planner: " << input.plan->message << "\n\n";
    if (!input.plan->robust.empty()) out << "Uncertainty: " << input.plan->robust << ".\n\n";
  } else {
    out << "No plan (the reference was given directly).\n\n";
  }
  out << "## Certificate (Theorem 1)\n\n";
  out << (input.certificate ? certificate_sentence(*input.certificate)
                            : std::string("No certificate was computed."))
      << "\n\n";
  out << "## Tracking\n\n";
  if (input.plants.empty()) {
    out << "No closed-loop simulation was run.\n\n";
  } else {
    out << "| plant | final abs ln(y/y_ref) | max abs ln(y/y_ref) | "
        << with_unit("settling (1 %)", input.units.time) << " | "
        << rate_label("observed decay", input.units) << " | time saturated | mean residual |\n";
    out << "|---|---|---|---|---|---|---|\n";
    for (const PlantOutcome& p : input.plants) out << plant_row(p) << "\n";
    out << "\n";
    for (const PlantOutcome& p : input.plants) {
      for (const std::string& w : p.warnings) out << "- " << p.plant << ": " << w << "\n";
    }
  }
  out << production_markdown(input.production, input.units);
  for (const std::string& note : input.notes) out << "- " << note << "\n";
  if (!input.notes.empty()) out << "\n";
  if (!input.figures.empty()) out << "## Figures\n\n";
  for (const FigureLink& f : input.figures) {
    out << "![" << f.caption << "](" << f.file << ")\n\n";
  }
  if (!input.files.empty()) {
    out << "## Files\n\n";
    for (const std::string& f : input.files) out << "- `" << f << "`\n";
  }
  return out.str();
}

nlohmann::json summary_json(const SummaryInput& input) {
  nlohmann::json plants = nlohmann::json::array();
  for (const PlantOutcome& p : input.plants) plants.push_back(plant_json(p));
  nlohmann::json figures = nlohmann::json::array();
  for (const FigureLink& f : input.figures) {
    figures.push_back({{"caption", f.caption}, {"file", f.file}});
  }
  return {{"title", input.title},
          {"source", input.source},
          {"plan", input.plan ? plan_json(*input.plan) : nlohmann::json(nullptr)},
          {"certificate",
           input.certificate ? certificate_json(*input.certificate) : nlohmann::json(nullptr)},
          {"plants", plants},
          {"production", production_summary_json(input.production)},
          {"figures", figures},
          {"files", input.files},
          {"notes", input.notes}};
}

void write_summary(const SummaryInput& input, const std::filesystem::path& out_dir) {
  io::write_file_atomically(out_dir / "summary.md", summary_markdown(input));
  io::write_json_atomically(out_dir / "summary.json", summary_json(input));
}

}  // namespace yieldtrack::report
