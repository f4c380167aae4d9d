#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/model_analysis.h>
#include <yieldtrack/model/standing_assumptions.h>

namespace yieldtrack {

ModelAnalysis analyze_model(const AgeModel& model, const ModelAnalysisOptions& options) {
  ModelAnalysis r;
  r.a1 = check_a1(model);  // before D* is computed: A1 and A2 are what D* rests on
  r.a2 = check_a2(model);
  AssumptionFields fields;
  fields.model = options.source;
  fields.bounds = options.source + ": dilution_bounds";
  fields.initial_profile = "initial_profile";
  if (!r.a2.ok) throw InputError(fields.bounds, "", r.a2.message);
  if (!r.a1.ok) throw InputError(fields.model, "", r.a1.message);
  const Equilibrium equilibrium = Equilibrium::compute(model);
  std::optional<AgeFunction> x0 = options.initial_profile;
  if (x0 && options.make_compatible) x0 = make_compatible(equilibrium, *x0);
  AssumptionSubject subject;  // the same checks as every other command
  subject.equilibrium = &equilibrium;
  subject.dilution_min = model.dilution_min;
  subject.dilution_max = model.dilution_max;
  subject.initial_profile = x0 ? &*x0 : nullptr;
  subject.model = false;  // A1, A2 above
  const StandingAssumptions checks = check_standing_assumptions(subject);
  r.b1 = check_b1(model, equilibrium.dilution());
  if (!r.b1.ok) throw InputError(fields.bounds, "", r.b1.message);
  r.dilution = equilibrium.dilution();
  r.mean_age = equilibrium.mean_age();
  r.spectrum = compute_spectrum(equilibrium, options.spectrum);
  r.box = r.spectrum.box;
  r.b3 = *checks.b3;
  if (x0) {
    r.a3 = *checks.a3;
    r.projection = equilibrium.projection([&](double a) { return (*x0)(a); });
    r.initial_profile = x0;
  }
  return r;
}

}  // namespace yieldtrack
