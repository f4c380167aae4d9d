// The standing assumptions of a scenario (tracker/scenario_assumptions.h).
#include <optional>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/scenario_assumptions.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack {

StandingAssumptions scenario_assumptions(const Scenario& scenario, const Equilibrium& plant,
                                         const ScenarioAssumptionOptions& options) {
  std::optional<AgeFunction> resolved;
  const AgeFunction* x0 = options.initial_profile;
  if (!x0 && !options.known)
    x0 = &resolved.emplace(resolve_initial_profile(scenario.initial_profile, plant));
  AssumptionSubject subject;
  subject.equilibrium = &plant;
  subject.dilution_min = scenario.model.dilution_min;
  subject.dilution_max = scenario.model.dilution_max;
  subject.validity = scenario.validity;
  subject.known_validity = options.known_validity;
  subject.reference_dilution = options.reference_dilution;
  const bool b3_known = options.known && options.known->b3;  // B3 is the plant's alone
  subject.b3 = options.b3 && !b3_known;
  if (options.reference) {
    if (!scenario.reference) throw InputError("reference", "", "is required");
    subject.reference = scenario.reference.get();
  }
  if (!options.known) {
    subject.initial_profile = x0;
    return check_standing_assumptions(subject);
  }
  StandingAssumptions checks = *options.known;  // only B2 and B3 are left
  subject.model = false;
  const StandingAssumptions rest = check_standing_assumptions(subject);
  checks.b2 = rest.b2;
  if (!(options.b3 && b3_known)) checks.b3 = rest.b3;
  return checks;
}

AssumptionFields scenario_fields(const Scenario& scenario) {
  AssumptionFields fields;
  if (scenario.plant_model) fields.model = "plant_model";
  if (scenario.reference) fields.reference_value = scenario.reference->type();
  return fields;
}

}  // namespace yieldtrack
