// The JSON report of a model analysis (`yieldtrack analyze-model --output`):
// {"model", "equilibrium_dilution", "calibrated_constants", "spectrum": [[re, im], ...],
//  "spectrum_count", "spectrum_complete", "spectrum_box": {"re_min", "re_max", "im_max"},
//  "initial_profile", "projection",
//  "assumptions": {"A1", "A2", "B1": {"ok", "message"}, "B3": {..., "lambda", "value",
//                  "sigma_max", "lambda_at_sigma_max"}, "A3": {..., "minimum", "argmin",
//                  "boundary_value", "birth_integral", "output"}}}
// Thread-safety: a pure function of its arguments.
#pragma once

#include <string>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/model/model_analysis.h>

namespace yieldtrack::io {

// `source` is written as "model" (the CLI writes the model file's name).
Json analysis_to_json(const ModelAnalysis& analysis, const AgeModel& model,
                      const std::string& source);

}  // namespace yieldtrack::io
