// Planning for every plant of an uncertainty box Theta (docs/design_loop.md):
// the proven range [D*_lo, D*_hi] of D*(theta) over Theta
// (model/equilibrium_enclosure.h) is the planner's robust equilibrium
// interval, so the plan satisfies, for every theta in Theta and every t,
//   D_min + margin <= D*(theta) - v'(t) <= D_max - margin      (ValidYref)
// (v = ln y_ref, v' certified through its coefficients' hull): robust class Y
// proven for the box. A min-time transition then takes at least
// ln(y1/y0) / (D*_lo - D_min - margin) up (y1 > y0) and
// ln(y0/y1) / (D_max - margin - D*_hi) down: the slowest plant sets the pace.
//
// Thread safety: like plan_reference (planner.h); the results are plain values.
#pragma once

#include <string>

#include <yieldtrack/model/equilibrium_enclosure.h>
#include <yieldtrack/model/uncertainty.h>
#include <yieldtrack/planner/planner.h>

namespace yieldtrack {

// InputError when the request also gives equilibrium_interval (the box
// determines it), and enclose_equilibrium's errors (a plant of the box
// breaking A1 or B1) naming the box's fields.
PlannedReference plan_robust_reference(const PlanRequest& request, const AgeModel& model,
                                       const Uncertainty& uncertainty,
                                       const PlanOptions& options = {},
                                       const EquilibriumEnclosureOptions& enclosure = {});

// "robust class Y proven for the box k0 ∈ [1.9, 2.1], m1 ∈ [0.08, 0.12]
// (D* ∈ [0.95, 1.05] proven)" for a robust plan, "" otherwise.
std::string robust_plan_line(const PlannedReference& planned);

}  // namespace yieldtrack
