// The EXPERIMENT.json format of `yieldtrack design-experiment` (docs/fit.md):
// {
//   "model": "model.json" | {...},      its constants are the nominal values
//   "initial_profile": "c * exp(-3*a)",  as in FIT.json (io/fit_json.h)
//   "constants": {"c": 1.0},             nominal values of names only the profile uses
//   "estimate": ["k0", "m1", "c"]        the names (bounds: nominal +- |nominal|)
//             | {"k0": {"initial": 3, "bounds": [2, 20]}, ...},   as in FIT.json
//   "duration": 10, "samples": 12,
//   "noise": "relative" | "absolute", "noise_level": 0.01,
//   "dilution": 1.0 | "schedule.csv" | {"t": [...], "D": [...]},   default: the nominal D*
//   "min_spacing": 0.4, "candidates": 401, "plant": {"steps_per_age": 32, "degree": 7}
// }
// The plan is written in fit's CSV format (io/reactor_log_csv.h) with a
// column `measure` (1 at the sampling times).
//
// Thread safety: the readers and writers keep no state; safe from any thread.
#pragma once

#include <filesystem>

#include <yieldtrack/identify/experiment_design.h>
#include <yieldtrack/io/json_util.h>

namespace yieldtrack::io {

DesignSpec parse_design(const Json& json, const std::filesystem::path& base_dir);
DesignSpec load_design_file(const std::filesystem::path& file);

// The plan as CSV: t,D,y,measure.
std::string design_plan_csv(const DesignResult& result);

// {"parameters", "nominal": {name: v}, "times", "equal_times",
//  "standard_errors": {name: {"d_optimal", "equal_spacing"}}, "log_det",
//  "equal_log_det", "equilibrium_dilution", "exchanges"}
Json design_result_json(const DesignResult& result);

}  // namespace yieldtrack::io
