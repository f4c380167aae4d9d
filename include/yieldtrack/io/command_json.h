// The JSON files the commands write, assembled in one place so that the CLI
// and the Python module write the same document for the same inputs:
//   verify-tracking --output: the result JSON (io/result_json.h; with an
//     uncertainty box, "robust": robust_verification_json) with the
//     certificate of Theorem 1 in "certificate" and what it covers in
//     "certificate_covers": {"run": bool, "law": "feedback", "not_covered": [...], "note"}
//     (tracker/certificate_coverage.h: an open-loop, sampled, noisy, late or
//     slew-limited run is not the system Theorem 1 is about);
//   certify --output: {"certificate", "scenario", "validity", "warnings", "lyapunov_check",
//     "robust" (with an uncertainty box)};
//   tune --output: {"tuning", "controller" (the tuned block to paste into a scenario), "scenario"}.
// `source` is what the file names as "scenario" (the CLI: the scenario path).
// Thread-safety: pure functions of their arguments.
#pragma once

#include <string>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/tracker/certificate_coverage.h>
#include <yieldtrack/tracker/certificate_scenario.h>
#include <yieldtrack/tracker/robust_certificate.h>
#include <yieldtrack/tracker/robust_verification.h>
#include <yieldtrack/tracker/tuning.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack::io {

Json certificate_coverage_to_json(const CertificateCoverage& coverage);
// series_values: as verification_to_json (io/result_json.h).
Json verification_output_json(const VerificationResult& result, const Scenario& scenario,
                              const Certificate& certificate, bool series_values = true);
// `series`: also the V series of the Lyapunov check; `robust`: the
// certificates over the scenario's uncertainty box, in "robust".
Json certify_output_json(const ScenarioCertificate& result, const std::string& source, bool series,
                         const RobustCertificate* robust = nullptr);
// {"plants", "certified", "worst_rate", "worst_at": {name: value}, "proven",
//  "message", "each": [{"at", "valid", "rate"}]}
Json robust_certificate_json(const RobustCertificate& robust);
// The proof over the box (tracker/box_certificate.h): "proven", "rate" (L
// proven for every plant; 0 when not proven), "equilibrium_interval",
// "parameters" {sigma, M, alpha1}, "sigma_max_sampled", "sub_boxes", "message".
Json box_rate_proof_json(const BoxRateProof& proof);
// {"plants", "in_class", "worst_final_error", "worst_final_at", "worst_settling_time"
//  (null: no plant settles), "never_settled", "worst_time_outside_capacity",
//  "harvest": [lo, hi], "band": {"t", "y_min", "y_max"} (y over the plants at each
//  output time), "message", "each": [{"at", "final_error", "settling_time",
//  "time_outside_capacity", "harvest", "in_class"}]}
Json robust_verification_json(const RobustVerification& robust);
Json tuning_output_json(const TuningResult& result, const std::string& source);

}  // namespace yieldtrack::io
