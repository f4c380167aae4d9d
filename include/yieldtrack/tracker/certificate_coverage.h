// What the certificate of Theorem 1 covers for a scenario's run.
//
// Theorem 1 is about the feedback law (D_CL) with its observer (z_dot) in
// continuous time, fed the exact output y (no noise, no delay) and applied by
// an ideal pump. The certificate verify-tracking reports is always that law's,
// on the scenario's reference and plant. A run that departs from it (an
// open-loop schedule, sampled data, a noisy or late sensor, a slewing pump) is
// not what the theorem proves anything about: the certificate then speaks of
// the feedback law only, and says so.
//
// Thread safety: a value type and pure functions; safe from any thread.
#pragma once

#include <string>
#include <vector>

#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/scenario.h>

namespace yieldtrack {

struct CertificateCoverage {
  bool covers_run = true;                // the run is the system Theorem 1 is about
  std::vector<std::string> not_covered;  // why not, one phrase per departure ("open loop", ...)
};

CertificateCoverage certificate_coverage(const Scenario& scenario);

// The departures joined: "open loop, sampled data (T = 0.05)"; empty when covered.
std::string certificate_coverage_text(const CertificateCoverage& coverage);

// certificate_summary(c) with what it covers when that is not this run:
// "certificate (feedback law on this reference; this run is open loop, not covered) VALID: ...".
std::string certificate_summary(const Certificate& c, const CertificateCoverage& coverage);

}  // namespace yieldtrack
