// The "uncertainty" block of the plan, scenario, certificate and pipeline
// formats (docs/design_loop.md):
//   "uncertainty": {"constants": {"k0": [1.9, 2.1], "mu": [0.08, 0.12]}}
// or, from the result of `yieldtrack fit`,
//   "uncertainty": {"fit": "fit_result.json", "level": 0.95}
// (path relative to the file that holds the block; level 0.95, the only
// level a fit result has, is the default). From a fit result the box of each
// model constant estimated is its profile_interval_95 where both ends are
// given, its interval_95 otherwise; names of the initial profile alone
// (profile_constants) are not model constants and are left out.
//
// Thread safety: the reader and writer keep no state; safe from any thread.
#pragma once

#include <filesystem>
#include <string>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/model/uncertainty.h>

namespace yieldtrack::io {

// The block at `path` (e.g. "uncertainty", "plan.uncertainty"); the box's
// rules against the model are validate(Uncertainty, AgeModel)'s.
Uncertainty parse_uncertainty(const Json& json, const std::filesystem::path& base_dir,
                              const std::string& path);

// {"source": "constants" | "fit", "constants": {"k0": [lo, hi], ...}} and,
// for a fit, "fit", "level" and "intervals" (which interval gave each range).
Json uncertainty_json(const Uncertainty& uncertainty);

}  // namespace yieldtrack::io
