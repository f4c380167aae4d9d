// The planned-reference JSON format (written by plan-reference, read by
// verify-tracking as {"type": "file", "path": ...}):
// {"type": "bspline_log", "degree", "knots", "coefficients", "domain": [0, T],
//  "periodic", "after_domain": "hold"|"repeat", "samples": {...}, "report": {...}}
// `knots` is the full knot vector (de Boor; what scipy.interpolate.BSpline
// takes), `coefficients` are those of v = ln y_ref.
#pragma once

#include <filesystem>

#include "io/json_util.h"
#include "model/reference.h"

namespace yieldtrack::io {

// Parses a bspline_log reference object (`path` is its JSON path).
ReferencePtr parse_bspline_reference(const Json& json, const std::string& path);
// Reads a reference file written by plan-reference.
ReferencePtr load_reference_file(const std::filesystem::path& file);

}  // namespace yieldtrack::io
