#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/model_analysis.h>

namespace yieldtrack {

ModelAnalysis analyze_model(const AgeModel& model, const ModelAnalysisOptions& options) {
  ModelAnalysis r;
  r.a1 = check_a1(model);
  r.a2 = check_a2(model);
  if (!r.a1.ok) throw InputError(options.source, "", r.a1.message);
  if (!r.a2.ok) throw InputError(options.source + ": dilution_bounds", "", r.a2.message);
  const Equilibrium equilibrium = Equilibrium::compute(model);
  r.dilution = equilibrium.dilution();
  r.mean_age = equilibrium.mean_age();
  r.b1 = check_b1(model, r.dilution);
  if (!r.b1.ok) throw InputError(options.source + ": dilution_bounds", "", r.b1.message);
  r.box = options.spectrum;
  r.spectrum = compute_spectrum(equilibrium, r.box);
  r.b3 = check_b3(equilibrium);
  if (options.initial_profile) {
    AgeFunction x0 = *options.initial_profile;
    if (options.make_compatible) x0 = make_compatible(equilibrium, x0);
    r.a3 = check_a3(equilibrium, x0);
    r.projection = equilibrium.projection([&](double a) { return x0(a); });
    r.initial_profile = x0;
  }
  return r;
}

}  // namespace yieldtrack
