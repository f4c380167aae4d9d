// The standing assumptions of a scenario's claims (model/standing_assumptions.h),
// for every entry point that takes a scenario (verify_tracking, certify_scenario,
// tune_scenario, the pipeline's and the sweep's cases): A1 and B3 of the
// simulated plant, A2 of the controller's bounds [D_min, D_max] (the planning
// model's dilution_bounds), B1 of the plant's D* in them, A3 of x0 resolved on
// the plant and B2 of the reference for the D* given.
//
// Thread safety: pure functions of their arguments.
#pragma once

#include <yieldtrack/model/standing_assumptions.h>
#include <yieldtrack/tracker/scenario.h>

namespace yieldtrack {

struct ScenarioAssumptionOptions {
  const AgeFunction* initial_profile = nullptr;  // x0 resolved on the plant; null: resolved here
  bool reference = true;                         // check B2
  double reference_dilution = 0;                 // D* for B2; 0: the plant's
  const ValidityReport* known_validity = nullptr;
  bool b3 = true;
  // A1, A2, B1 and A3 already checked for this plant, bounds and x0 (a
  // PrecomputedPlant's): reused, only B2 and B3 are checked (B3 too is
  // reused when `known` holds it: it depends on the plant alone).
  const StandingAssumptions* known = nullptr;
};

StandingAssumptions scenario_assumptions(const Scenario& scenario, const Equilibrium& plant,
                                         const ScenarioAssumptionOptions& options = {});

// The scenario's fields: "model", "model.dilution_bounds", "initial_profile",
// "reference" (the plant model's "plant_model" for A1 when one is given).
AssumptionFields scenario_fields(const Scenario& scenario);

}  // namespace yieldtrack
