// A scenario's analysis, computed once and carried across runs: everything
// that depends on the scenario's models, x0, plant settings and horizon only,
// and not on its controller or reference. That is the PrecomputedPlant of
// verify_tracking (D* of both models, x0 resolved, the plant's free output
// h(t), the rightmost roots of the spectrum, A1, A2, B1 and A3) and B3 of the
// simulated model (the certificate's model-only term, model/assumptions.h)
// with a memo of its B3 margins (one per sigma a certificate chose).
// A Python Scenario carries one per plant; a sweep's cases share one per plant.
//
//   verify_analysed(s, analysis)   = verify_tracking(s) without recomputing it
//   certify_verified(s, v, a)      = certify_scenario(s) reusing the run's
//                                    validity, sharp rate and the analysis
//
// Thread safety: ScenarioAnalysis is immutable once built and shared by
// shared_ptr<const>; ScenarioAnalyses::get() may be called from many threads
// at once (one lock; an analysis is built once per plant name, under it).
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <yieldtrack/tracker/certificate_scenario.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack {

struct ScenarioAnalysis {
  std::shared_ptr<const PrecomputedPlant> plant;
  // plant->assumptions with B3 of plant->simulated (ScenarioCertificateOptions::known_assumptions);
  // null when built without B3 (then certify_verified checks B3).
  std::shared_ptr<const StandingAssumptions> with_b3;
  // The certificate's B3 margins of plant->simulated, remembered across the
  // certificates of this analysis (tracker/b3_margin.h); null without B3.
  std::shared_ptr<const B3MarginMemo> b3_margins;
};

// precompute_plant(s) (InputError as verify_tracking for A1, A2, B1, A3) and,
// with `b3` (what a certificate needs), B3.
ScenarioAnalysis analyse_scenario(const Scenario& s, bool b3 = true);

// verify_tracking(s) on an analysis of a scenario with the same models, x0
// and plant settings (the caller guarantees it).
VerificationResult verify_analysed(const Scenario& s, const ScenarioAnalysis& analysis,
                                   bool compare = false);

// certify_scenario(s) after `verified` = verify_analysed(s, analysis): the
// validity report, the sharp rate, D* and the standing assumptions reused.
ScenarioCertificate certify_verified(const Scenario& s, const VerificationResult& verified,
                                     const ScenarioAnalysis& analysis);

// The analyses of one scenario, by plant name, each built (with B3) on first use.
class ScenarioAnalyses {
 public:
  // The analysis of `s` (whose models, x0 and plant options are those of
  // every scenario given to this object; only the plant name may differ).
  std::shared_ptr<const ScenarioAnalysis> get(const Scenario& s) const;

 private:
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::shared_ptr<const ScenarioAnalysis>> by_plant_;
};

}  // namespace yieldtrack
