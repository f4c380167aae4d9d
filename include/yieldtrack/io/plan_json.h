// The plan JSON format (`yieldtrack plan-reference PLAN.json`):
// {
//   "model": "../paper/model.json" | {model object},   path relative to the plan file
//   "kind": "transition" | "periodic",
//   "horizon": 5,                  duration (transition) or period; optional for min_time
//   "from": 1, "to": 3,            transitions only
//   "knots": 16,                   equal knot intervals
//   "degree": 3,                   3 (default) or 5
//   "objective": {"type": "harvest", "weight": "1+0.8*sin(2*pi*t/2)"}
//                | {"type": "demand", "demand": "2+0.5*sin(2*pi*t/12)"}
//                | {"type": "yield" | "margin" | "min_time"} | "margin",
//   "smoothness": 0,               weight of int v''^2 dt
//   "margin": 0.05,                validity margin (least margin for "margin")
//   "equilibrium_interval": [0.9, 1.1],   robust interval for D* (default: nominal D*)
//   "uncertainty": {"constants": {"k0": [1.9, 2.1]}} | {"fit": "fit_result.json", "level": 0.95},
//                                  plan for every plant of the box (io/uncertainty_json.h;
//                                  instead of equilibrium_interval)
//   "bounds": {"y_min": 1, "y_max": 3},   capacity (transitions: default [from, to])
//   "slew": 0.5                    |v''| limit
// }
// Formulas are in t, with pi and the model's constants defined. Unknown keys
// are errors naming their JSON path; so are bad values (the planner's rules
// are checked here too, so errors carry the full path, e.g. "plan.knots").
//
// Thread safety: PlanSpec is a plain value, safe to share read-only; the reader keeps no state and
// is safe to call from any thread.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/uncertainty.h>
#include <yieldtrack/planner/planner.h>

namespace yieldtrack::io {

struct PlanSpec {
  std::string source;  // where it came from
  AgeModel model;
  PlanRequest request;
  // "from": "initial" (transitions): y(0) = <p, x0> of the pipeline's initial
  // profile, filled in by the pipeline before planning (request.from holds `to`
  // until then).
  bool from_initial = false;
  std::optional<Uncertainty> uncertainty;  // plan for every plant of this box
};

// `path` is the JSON path of the plan object ("" for a plan file, "plan" in a pipeline).
// `check_request` false: the request's rules that need the model's D* are left
// to check_plan_request (a front end that puts functions into the model after
// reading, such as Python callables, calls it then).
PlanSpec parse_plan(const Json& json, const std::filesystem::path& base_dir,
                    const std::string& path = "", bool check_request = true);
// The planner's rules for the request on the spec's model (interval orders,
// knot counts, admissible slopes for the model's D*), with `path` in front.
void check_plan_request(const PlanSpec& spec, const std::string& path = "");
PlanSpec load_plan_file(const std::filesystem::path& file);

// Plans the spec's request on its model (D* from the model; with an
// uncertainty box, for every plant of it: plan_robust_reference) and reports
// planner InputErrors with `path` in front of the field.
PlannedReference plan_from_spec(const PlanSpec& spec, const PlanOptions& options = {},
                                const std::string& path = "");

}  // namespace yieldtrack::io
