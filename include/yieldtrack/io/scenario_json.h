// The scenario JSON of verify-tracking (README.md):
// { "model": "model.json" | {...},            path relative to the scenario file
//   "plant_model": "..." | {...},              optional, the simulated model
//   "initial_profile": see io/scenario_blocks.h (shared with the pipeline),
//   "reference": {"type": "constant", "value"} | {"type": "ramp", "offset", "slope"}
//              | {"type": "paper_periodic", "mean", "amplitude", "omega"}
//              | {"type": "polynomial_transition", "from", "to", "duration"}
//              | {"type": "formula", "y", "derivative" (optional, checked against y),
//                 "constants", "tail", "tail_time"}
//              | {"type": "file", "path"}
//              | {"type": "table", "path", "knots", "smoothing"} (io/table_reference.h),
//   "controller": see io/scenario_blocks.h (gamma, l1, l2 or observer_gains, ...),
//   "simulation": see io/scenario_blocks.h ("horizon" is required here),
//   "allow_invalid_reference": false }
// Unknown keys and bad values are InputErrors naming the JSON path.
//
// Thread safety: the readers keep no state and are safe to call from any thread; the Scenario they
// return is safe to share read-only.
#pragma once

#include <filesystem>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/io/scenario_blocks.h>
#include <yieldtrack/tracker/scenario.h>

namespace yieldtrack::io {

// `base_dir` resolves relative model and reference paths.
Scenario parse_scenario(const Json& json, const std::filesystem::path& base_dir);

// Blocks of a scenario that parse_scenario may take from another scenario
// instead of reading them again (their formulas parsed, the model built and
// calibrated): for scenarios whose blocks are the same JSON, as the cases of
// a sweep that varies other blocks. A plain value; the scenario it points to
// is only read (share it read-only between threads).
struct KnownScenarioBlocks {
  const Scenario* scenario = nullptr;  // parsed from JSON whose blocks below are equal
  bool models = false;                 // "model" and "plant_model"
  bool initial_profile = false;        // "initial_profile" (with models: it is read on them)
  bool reference = false;              // "reference" (shared: a reference is immutable)
};
// As parse_scenario(json, base_dir), the blocks named in `known` taken from
// known.scenario (the caller guarantees that they are the same JSON).
Scenario parse_scenario(const Json& json, const std::filesystem::path& base_dir,
                        const KnownScenarioBlocks& known);
Scenario load_scenario_file(const std::filesystem::path& file);

ReferencePtr parse_reference(const Json& json, const std::filesystem::path& base_dir,
                             const std::string& path);

}  // namespace yieldtrack::io
