// The FIT.json format of `yieldtrack fit` (docs/fit.md), and its result:
// {
//   "model": "model.json" | {...},          the model (its constants are the defaults)
//   "initial_profile": "c * exp(-3*a)" | number | {"formula": ...} | {"a": [...], "value": [...]}
//                    | {"equilibrium": y0 | "name"},  optionally with "make_compatible": true;
//                      x0 at the log's first row (required here or in every data entry)
//   "data": "run1.csv" | {"t": [...], "D": [...], "y": [... | null]}
//         | [{"path": "run1.csv", "initial_profile": ...} | {"t": ..., "D": ..., "y": ...}, ...],
//   "estimate": {"k0": {"initial": 5.0, "bounds": [2.0, 20.0]}, ...},
//   "constants": {"r": 3},                   fixed values of names only the profiles use
//   "noise": "relative" | "absolute",        default relative (residuals in ln y)
//   "starts": 4, "seed": 1, "profiles": true, "max_iterations": 100, "samples": 0,
//   "loss": {"type": "none" | "huber" | "cauchy" | "soft_l1", "scale": 0.03},
//   "plant": {"steps_per_age": 32, "degree": 7}
// }
// CSV files are io/reactor_log_csv.h; relative paths resolve against the
// FIT.json's folder. The result JSON is fit_result_json's.
//
// Thread safety: the readers and writers keep no state; safe from any thread.
#pragma once

#include <filesystem>

#include <yieldtrack/identify/fit.h>
#include <yieldtrack/io/json_util.h>

namespace yieldtrack::io {

struct FitDocument {
  FitSpec spec;
  Json model;  // the model JSON as an object (a file's content inlined)
};

FitDocument parse_fit(const Json& json, const std::filesystem::path& base_dir);
FitDocument load_fit_file(const std::filesystem::path& file);

// {"initial": v, "bounds": [lo, hi]} of each estimate, read by `r` at "estimate".
std::vector<EstimatedConstant> parse_estimates(const Json& json, const std::string& path);
// The initial profile forms above, at `path`.
ProfileSpec parse_profile(const Json& json, const std::string& path);
// A model given by file name (relative to base_dir) or inline, as an object.
Json model_object(const Json& json, const std::filesystem::path& base_dir, const std::string& path);

// The model JSON with the estimates in its constants (calibration kept).
Json fitted_model_json(const Json& model, const FitResult& result);

// {"parameters", "estimates": {name: {"value", "standard_error", "interval_95",
//  "profile_interval_95"}}, "covariance", "correlation", "covariance_rank",
//  "converged", "iterations", "samples", "residual_sd", "t_quantile", "noise",
//  "equilibrium_dilution": {"value", "standard_error"}, "warnings", "notes",
//  "starts", "profiles", "experiments", "profile_constants", "fitted_model"}
// (undetermined numbers are null).
Json fit_result_json(const FitResult& result, const FitDocument& document);

}  // namespace yieldtrack::io
