// The model JSON format (see README, "Model format"):
// { "age_max": 2, "mortality": "mu", "birth_kernel": "k0*a*(2-a)",
//   "output_weight": "1", "constants": {"mu": 0.1, "k0": 2},
//   "dilution_bounds": [0.5, 1.5],
//   "calibrate": {"constant": "k0", "equilibrium_dilution": 1.0},
//   "units": {"time": "h", "biomass": "g/L"} }   (optional, labels only: model/units.h)
// A function is a formula string in `a` or {"a": [...], "value": [...]}.
// Unknown keys are errors.
//
// Thread safety: the readers keep no state; safe to call from any thread.
#pragma once

#include <filesystem>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/model/age_model.h>

namespace yieldtrack::io {

// `path` is the JSON path of `json` (e.g. "model" or "plant_model").
FunctionSpec parse_function_spec(const Json& json, const std::string& path);
// {"name": number, ...} at `path` (a model's constants, a fit's fixed profile constants).
Constants parse_constants(const Json& json, const std::string& path);
ModelSpec parse_model_spec(const Json& json, const std::string& path = "");
// Reads a model file, or an inline object; builds (and calibrates) it.
AgeModel load_model_file(const std::filesystem::path& file);
// `json` is either a path string (relative to `base_dir`) or an inline object.
AgeModel load_model(const Json& json, const std::filesystem::path& base_dir,
                    const std::string& path);

// {"time": "h" | null, "biomass": "g/L" | null} (null: not given).
Json units_to_json(const ModelUnits& units);
// InputError at `path`.units.time/biomass when `plant` names another unit than `model`.
void check_same_units(const ModelUnits& model, const ModelUnits& plant, const std::string& path);

}  // namespace yieldtrack::io
