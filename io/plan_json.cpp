#include <cmath>

#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/plan_json.h>
#include <yieldtrack/io/uncertainty_json.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/planner/robust_plan.h>

namespace yieldtrack::io {
namespace {

PlanObjectiveType objective_type(const std::string& name, const std::string& path) {
  for (auto type :
       {PlanObjectiveType::kYield, PlanObjectiveType::kHarvest, PlanObjectiveType::kDemand,
        PlanObjectiveType::kMargin, PlanObjectiveType::kMinTime})
    if (objective_name(type) == name) return type;
  throw InputError(path, "\"" + name + "\"",
                   "must be one of \"yield\", \"harvest\", \"demand\", \"margin\", \"min_time\"");
}

// A formula in t, checked to be finite on [0, horizon].
AgeFunction time_formula(const Json& json, const std::string& path, const Constants& constants,
                         double horizon) {
  AgeFunction f = json.is_number()
                      ? AgeFunction::constant(as_number(json, path))
                      : AgeFunction::formula(as_string(json, path), constants, path, "t");
  const double span = horizon > 0 ? horizon : 1.0;
  for (int i = 0; i <= 1000; ++i) {
    const double t = span * i / 1000;
    if (!std::isfinite(f(t)))
      throw InputError(path, brief(json),
                       "evaluates to " + format_number(f(t)) + " at t = " + format_number(t) +
                           " (must be finite on [0, horizon])");
  }
  return f;
}

// A demand is a product outflow: negative values are an input error. Checked
// on the same 1001 samples of [0, horizon] as the finiteness.
void require_nonnegative_samples(const AgeFunction& f, const Json& json, const std::string& path,
                                 double horizon) {
  const double span = horizon > 0 ? horizon : 1.0;
  for (int i = 0; i <= 1000; ++i) {
    const double t = span * i / 1000;
    if (f(t) < 0)
      throw InputError(path, brief(json),
                       "is " + format_number(f(t)) + " at t = " + format_number(t) +
                           " (a demand is a product outflow and must be >= 0)");
  }
}

void parse_objective(const Json& json, const std::string& path, const Constants& constants,
                     PlanRequest& request) {
  if (json.is_string()) {
    request.objective = objective_type(json.get<std::string>(), path);
    return;
  }
  ObjectReader r(json, path);
  request.objective = objective_type(r.required_string("type"), r.child_path("type"));
  if (const Json* w = r.optional("weight")) {
    if (request.objective != PlanObjectiveType::kYield &&
        request.objective != PlanObjectiveType::kHarvest)
      throw InputError(r.child_path("weight"), brief(*w), "is used by yield and harvest only");
    request.weight = time_formula(*w, r.child_path("weight"), constants, request.horizon);
  }
  if (request.objective == PlanObjectiveType::kDemand) {
    const Json& demand = r.required("demand");
    request.demand = time_formula(demand, r.child_path("demand"), constants, request.horizon);
    require_nonnegative_samples(request.demand, demand, r.child_path("demand"), request.horizon);
  }
  r.finish();
}

void parse_bounds(const Json& json, const std::string& path, PlanRequest& request) {
  ObjectReader r(json, path);
  if (r.has("y_min")) request.y_min = r.required_number("y_min");
  if (r.has("y_max")) request.y_max = r.required_number("y_max");
  r.finish();
}

}  // namespace

PlanSpec parse_plan(const Json& json, const std::filesystem::path& base_dir,
                    const std::string& path, bool check_request) {
  ObjectReader r(json, path);
  PlanSpec spec;
  spec.model = load_model(r.required("model"), base_dir, r.child_path("model"));
  PlanRequest& q = spec.request;
  const std::string kind = r.required_string("kind");
  if (kind != "transition" && kind != "periodic")
    throw InputError(r.child_path("kind"), "\"" + kind + "\"",
                     "must be \"transition\" or \"periodic\"");
  q.kind = kind == "transition" ? PlanKind::kTransition : PlanKind::kPeriodic;
  q.horizon = r.optional_number("horizon", 0.0);
  if (q.kind == PlanKind::kTransition) {
    const Json& from = r.required("from");
    q.to = r.required_number("to");
    spec.from_initial = from.is_string() && from.get<std::string>() == "initial";
    q.from = spec.from_initial ? q.to : as_number(from, r.child_path("from"));
  } else {
    for (const char* key : {"from", "to"})
      if (r.has(key)) throw InputError(r.child_path(key), "", "is for transitions only");
  }
  q.knots = r.optional_int("knots", q.knots);
  q.degree = r.optional_int("degree", q.degree);
  parse_objective(r.required("objective"), r.child_path("objective"), spec.model.constants, q);
  if (!r.has("horizon") && q.objective != PlanObjectiveType::kMinTime)
    throw InputError(r.child_path("horizon"), "", "is required (duration or period)");
  q.smoothness = r.optional_number("smoothness", q.smoothness);
  if (r.has("margin")) q.margin = r.required_number("margin");
  if (const Json* e = r.optional("equilibrium_interval")) {
    const std::vector<double> v = as_numbers(*e, r.child_path("equilibrium_interval"));
    if (v.size() != 2)
      throw InputError(r.child_path("equilibrium_interval"), brief(*e), "must be [D*_lo, D*_hi]");
    q.equilibrium_interval = std::make_pair(v[0], v[1]);
  }
  if (const Json* u = r.optional("uncertainty")) {
    if (q.equilibrium_interval)
      throw InputError(r.child_path("equilibrium_interval"),
                       brief(r.required("equilibrium_interval")),
                       "is computed from uncertainty (the proven D* range over the box); give "
                       "one of them");
    spec.uncertainty = parse_uncertainty(*u, base_dir, r.child_path("uncertainty"));
    validate(*spec.uncertainty, spec.model);
  }
  if (const Json* b = r.optional("bounds")) parse_bounds(*b, r.child_path("bounds"), q);
  if (r.has("slew")) q.slew = r.required_number("slew");
  r.finish();
  if (check_request) check_plan_request(spec, path);
  return spec;
}

// The planner's rules (interval orders, knot counts, admissible slopes for
// the model's D*, ...), reported with full paths.
void check_plan_request(const PlanSpec& spec, const std::string& path) {
  if (spec.from_initial) return;  // checked when the pipeline has set `from`
  try {
    steady_state_objective(spec.request, equilibrium_dilution(spec.model), spec.model.dilution_min,
                           spec.model.dilution_max);
  } catch (const InputError& e) {
    throw path.empty() ? e : e.within(path);
  }
}

PlanSpec load_plan_file(const std::filesystem::path& file) {
  PlanSpec spec = parse_plan(read_json_file(file), file.parent_path(), "");
  spec.source = file.string();
  return spec;
}

PlannedReference plan_from_spec(const PlanSpec& spec, const PlanOptions& options,
                                const std::string& path) {
  if (spec.from_initial) {
    throw InputError(path.empty() ? "from" : path + ".from", "initial",
                     "\"initial\" takes y(0) = <p, x0> of a pipeline's initial_profile; "
                     "give a number here");
  }
  try {
    if (spec.uncertainty)
      return plan_robust_reference(spec.request, spec.model, *spec.uncertainty, options);
    return plan_reference(spec.request, spec.model, options);
  } catch (const InputError& e) {
    throw path.empty() ? e : e.within(path);
  }
}

}  // namespace yieldtrack::io
