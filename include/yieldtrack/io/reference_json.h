// The planned-reference JSON format (written by plan-reference, read by
// verify-tracking as {"type": "file", "path": ...}):
// {"type": "bspline_log", "degree", "knots", "coefficients", "domain": [0, T],
//  "periodic", "after_domain": "hold"|"repeat", "samples": {...}, "report": {...}}
// `knots` is the full knot vector (de Boor; what scipy.interpolate.BSpline
// takes), `coefficients` are those of v = ln y_ref.
//
// Thread safety: the readers and writers keep no state and are safe to call from any thread; the
// references they return are immutable and safe to share.
#pragma once

#include <filesystem>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/model/reference.h>
#include <yieldtrack/planner/planner.h>

namespace yieldtrack::io {

// Parses a bspline_log reference object (`path` is its JSON path).
ReferencePtr parse_bspline_reference(const Json& json, const std::string& path);
// Reads a reference file written by plan-reference.
ReferencePtr load_reference_file(const std::filesystem::path& file);
// The same, as the concrete B-spline type.
std::shared_ptr<const BsplineLogReference> parse_bspline_log_reference(const Json& json,
                                                                       const std::string& path);

// The reference JSON of a usable plan (InputError/NumericalError via
// PlanSummary::require_usable otherwise): knots, coefficients, `samples`
// equally spaced points on [0, T] of t, y, ydot and the tracked-regime
// dilution D* - y'/y, and the plan's report.
//   Periodic convention: knots t_j = (j - k) T / n, j = 0..n + 2k, and n + k
//   coefficients whose last k repeat the first k, so that
//   scipy.interpolate.BSpline(knots, coefficients, degree, extrapolate="periodic")
//   evaluates ln y_ref for every t. Clamped: end knots repeated k + 1 times;
//   evaluate on [0, T] and hold the end value after T.
Json reference_to_json(const PlannedReference& planned, int samples = 201);
// InputError("samples") unless samples >= 2 (reference_to_json's rule, to check first).
void check_reference_samples(int samples);
// Writes it atomically.
void write_reference_file(const std::filesystem::path& file, const PlannedReference& planned,
                          int samples = 201);

}  // namespace yieldtrack::io
