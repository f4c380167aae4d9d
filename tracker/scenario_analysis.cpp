// A scenario's analysis, shared across runs (tracker/scenario_analysis.h).
#include <yieldtrack/tracker/scenario_analysis.h>
#include <yieldtrack/tracker/scenario_assumptions.h>

namespace yieldtrack {

ScenarioAnalysis analyse_scenario(const Scenario& s, bool b3) {
  ScenarioAnalysis a;
  a.plant = std::make_shared<const PrecomputedPlant>(precompute_plant(s));
  if (!b3) return a;
  ScenarioAssumptionOptions checks;
  checks.known = a.plant->assumptions.get();
  checks.reference = false;  // B2 is the reference's: checked by each run
  a.with_b3 = std::make_shared<const StandingAssumptions>(
      scenario_assumptions(s, *a.plant->simulated, checks));
  a.b3_margins = std::make_shared<const B3MarginMemo>(a.plant->simulated);
  return a;
}

VerificationResult verify_analysed(const Scenario& s, const ScenarioAnalysis& analysis,
                                   bool compare) {
  VerificationOptions options;
  options.compare = compare;
  options.precomputed = analysis.plant;
  return verify_tracking(s, options);
}

ScenarioCertificate certify_verified(const Scenario& s, const VerificationResult& verified,
                                     const ScenarioAnalysis& analysis) {
  ScenarioCertificateOptions options;
  options.known_asymptotic_rate = verified.asymptotic_rate;
  options.known_plant_equilibrium = analysis.plant->simulated;
  options.known_assumptions = analysis.with_b3 ? analysis.with_b3 : analysis.plant->assumptions;
  options.known_b3_margins = analysis.b3_margins;
  return certify_scenario(s, options, &verified.validity);
}

std::shared_ptr<const ScenarioAnalysis> ScenarioAnalyses::get(const Scenario& s) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it = by_plant_.find(s.plant.plant);
  if (it == by_plant_.end())
    it = by_plant_
             .emplace(s.plant.plant, std::make_shared<const ScenarioAnalysis>(analyse_scenario(s)))
             .first;
  return it->second;
}

}  // namespace yieldtrack
