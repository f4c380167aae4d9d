// The result JSON of verify-tracking:
// { "plant": {...}, "series": {"t", "y", "y_ref", "dilution", "z1", "z2", "log_error"},
//   "metrics": {...}, "validity": {...}, "initial_profile": {...}, "warnings": [...],
//   "reference": {"type", "fit": {...} (a table reference, io/table_reference.h)},
//   "units": {"time", "biomass"} (the planning model's, null when not given),
//   "galerkin": {"residual": [...], "residual_relative": [...], "eigenvalues": [...]},  (galerkin)
//   "compare": {...},                                                                  (--compare)
//   "asymptotic_rate": {...},            (io/certificate_json.h; the observed one is
//   metrics.decay_rate) "certificate": {...} }                         (filled by the caller, see
//   add_certificate)
// Infinite times (t_crit of a reference that never recovers, open violation
// ends) are written as null.
//
// Thread safety: pure functions of their arguments; safe to call from any thread.
#pragma once

#include <string>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack::io {

Json validity_to_json(const ValidityReport& report);
// {"type"} and, for a table reference, "fit" (io/table_reference.h).
Json reference_to_result_json(const YieldReference& reference);
Json metrics_to_json(const TrackingMetrics& metrics);
// series_values = false: "series" holds empty arrays, placeholders for the
// vectors of series_number_arrays() (a writer takes the numbers from them).
Json verification_to_json(const VerificationResult& result, const Scenario& scenario,
                          bool series_values = true);
// The placeholders of `result` (verification_to_json(..., false)) and r's series;
// valid while both live and `result` keeps its "series" entries.
NumberArrays series_number_arrays(const Json& result, const VerificationResult& r);
// The place for the certificate section (another module computes it).
void add_certificate(Json& result, Json certificate);
// CSV: t,y,y_ref,dilution,z1,z2,log_error (and residual for galerkin).
std::string series_to_csv(const VerificationResult& result);

}  // namespace yieldtrack::io
