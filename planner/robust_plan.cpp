// A plan valid for every plant of an uncertainty box: the proven D* range as
// the planner's robust equilibrium interval.
#include <yieldtrack/model/errors.h>
#include <yieldtrack/planner/robust_plan.h>

namespace yieldtrack {

PlannedReference plan_robust_reference(const PlanRequest& request, const AgeModel& model,
                                       const Uncertainty& uncertainty, const PlanOptions& options,
                                       const EquilibriumEnclosureOptions& enclosure_options) {
  if (request.equilibrium_interval)
    throw InputError("equilibrium_interval",
                     "[" + format_number(request.equilibrium_interval->first) + ", " +
                         format_number(request.equilibrium_interval->second) + "]",
                     "is computed from " + uncertainty.path +
                         " (the proven D* range over the box); give one of them");
  const EquilibriumEnclosure enclosure = enclose_equilibrium(model, uncertainty, enclosure_options);
  PlanRequest robust = request;
  robust.equilibrium_interval = std::make_pair(enclosure.lo, enclosure.hi);
  PlannedReference planned;
  try {
    planned = plan_reference(robust, model, options);
  } catch (const InputError& e) {
    if (e.field() != "equilibrium_interval") throw;
    throw InputError(uncertainty.path, box_text(uncertainty),
                     "its proven D* range " + e.value() + " " + e.rule());
  }
  planned.uncertainty = uncertainty;
  planned.enclosure = enclosure;
  return planned;
}

std::string robust_plan_line(const PlannedReference& planned) {
  if (!planned.uncertainty || !planned.enclosure || !planned.summary.ok) return "";
  return "robust class Y proven for the box " + box_text(*planned.uncertainty) + " (D* \u2208 [" +
         format_number(planned.enclosure->lo) + ", " + format_number(planned.enclosure->hi) +
         "] proven)";
}

}  // namespace yieldtrack
