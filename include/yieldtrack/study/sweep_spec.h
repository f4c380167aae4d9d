// The sweep JSON format (`yieldtrack sweep SWEEP.json --out-dir DIR`):
// {
//   "base": "startup.json" | {...},   a scenario (verify-tracking), a pipeline
//                                     (it has "plan") or a fit (it has "estimate"
//                                     and "data": yieldtrack fit): inline or a path
//   "vary": [ {"path": "controller.gamma", "values": [1, 2, 4]},
//             {"path": "plant_model.constants.k0", "range": [1.8, 2.2], "count": 5,
//              "log": false},
//             {"path": "...", "uniform": [lo, hi]} | {"normal": [mean, sd]}
//                                                  | {"lognormal": [mu, sigma]} ],
//   "design": "grid" | "monte_carlo" | "latin_hypercube",
//   "samples": 1000, "seed": 7,       monte_carlo and latin_hypercube
//   "certify": false,                 also certify each case (Theorem 1)
//   "box_sample": {"samples": 16, "seed": 1}
//                                     a base scenario with an "uncertainty" box: the
//                                     plants each case is certified on (box_plants)
// }
// A path is a JSON path into the base: keys joined by '.', array elements as
// [i] ("controller.observer_gains[0]"). A path may go through a model given
// as a file name: the file is read and the model inlined. Unknown keys, an
// unknown path, a value of the wrong type, an empty range, bad distribution
// parameters and more than `case_limit` cases are InputErrors naming the
// field (vary[1].range, samples, ...). With a box in a base scenario, a
// parameter that is a constant of the box in the simulated model
// (plant_model.constants.k0, or model.constants.k0 without a plant model) is
// an InputError on vary[i].path: the box's plants set that constant.
//
// Thread safety: SweepSpec is a plain value, safe to share read-only; the
// readers keep no state.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/tracker/robust_certificate.h>

namespace yieldtrack::study {

using io::Json;

struct Parameter {
  enum class Kind { kValues, kRange, kUniform, kNormal, kLognormal };
  std::string path;
  Kind kind = Kind::kValues;
  std::vector<Json> values;      // kValues; kRange: the count points, lo..hi (geometric if log)
  double first = 0, second = 0;  // distributions: [lo, hi], [mean, sd] or [mu, sigma]
  bool is_distribution() const { return kind >= Kind::kUniform; }
};

enum class Design { kGrid, kMonteCarlo, kLatinHypercube };

struct SweepSpec {
  Json base;                       // the base scenario or pipeline, file references inlined
  bool pipeline = false;           // the base has "plan": plan, then verify
  bool fit = false;                // the base has "estimate" and "data": fit (identify/fit.h)
  std::filesystem::path base_dir;  // resolves the base's relative paths
  std::vector<Parameter> vary;
  Design design = Design::kGrid;
  long samples = 0;  // monte_carlo, latin_hypercube
  std::uint64_t seed = 0;
  bool certify = false;
  bool box = false;             // a scenario base with "uncertainty": each case certified over it
  BoxSampleOptions box_sample;  // its plants (samples, seed; the cases run in parallel)
  long case_count() const;      // grid: the product of the value counts
};

inline constexpr long kDefaultCaseLimit = 100000;

// `base_dir` resolves "base" when it is a path. Cases above `case_limit` are
// an InputError on "samples" (or "vary" for a grid) unless the limit is raised.
SweepSpec parse_sweep_spec(const Json& json, const std::filesystem::path& base_dir,
                           long case_limit = kDefaultCaseLimit);
SweepSpec load_sweep_file(const std::filesystem::path& file, long case_limit = kDefaultCaseLimit);

std::string design_name(Design design);  // "grid", "monte_carlo", "latin_hypercube"

}  // namespace yieldtrack::study
