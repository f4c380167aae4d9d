// How much memory and work a run will take, estimated from its inputs
// before anything runs, and the limits beyond which yieldtrack refuses a run
// unless the user allows it explicitly (`--allow-large-run`).
//
// The estimates are upper-bound style counts, not measurements:
//   closed loop      samples n = horizon / output_step (and horizon / sample_period):
//                    ~12 series of n doubles, ~100 operations per sample;
//   characteristics  m = A * steps_per_age nodes per age, N = (horizon + A) * m nodes:
//                    memory ~ 8 (2 N + 4 m q), work ~ N m q (q Gauss points per panel);
//   galerkin         b = 2 pairs + 2 basis functions: work ~ n b^2;
//   upwind           c cells, steps = horizon c / (cfl A): memory ~ 48 c, work ~ 10 steps c;
//   plan             k knots, s spans' quadrature nodes: memory ~ 8 (k s)^2, work ~ 100 (k s)^2;
//   outputs          what is written: n samples of each series, 28 bytes a number in
//                    JSON (shortest round-trip digits, separator, line break) and 25 in
//                    CSV (%.17g and a comma; the CSV text is also held in memory), and
//                    0.5 MB for each SVG figure (its lines are thinned to the pixel).
//                    The estimate is an upper bound within a factor 2 of the files written.
// Limits (ResourceLimits): 1 GB of memory, 1 GB of output and 1e10 operations (about a minute).
// Free functions on plain values: safe to call from any thread.
#pragma once

#include <string>
#include <vector>

#include <yieldtrack/io/pipeline_json.h>
#include <yieldtrack/io/plan_json.h>
#include <yieldtrack/tracker/scenario.h>

namespace yieldtrack::io {

// The inputs of one part of a run and what that part costs.
struct ResourceDriver {
  std::vector<std::string> fields;  // "simulation.horizon = 1e+09", ...
  double memory_bytes = 0, work = 0;
  double output_bytes = 0;
};

struct ResourceEstimate {
  double memory_bytes = 0;
  double work = 0;                      // elementary operations
  double output_bytes = 0;              // the files written
  std::vector<ResourceDriver> drivers;  // the parts, each with its inputs
};

struct ResourceLimits {
  double memory_bytes = 1e9;
  double work = 1e10;
  double output_bytes = 1e9;
  double progress_work = 1e8;  // runs above this report progress on stderr
};

ResourceEstimate estimate_scenario(const Scenario& scenario);
ResourceEstimate estimate_pipeline(const PipelineSpec& spec);
ResourceEstimate estimate_plan(const PlanSpec& spec, int samples);

// What verify-tracking writes for `scenario`: the result JSON (its series,
// the Galerkin residuals), with `csv` the CSV, and `figures` SVG files.
ResourceEstimate estimate_verification_outputs(const Scenario& scenario, bool csv, int figures);
// What the pipeline writes: result JSON per plant, with `csv` the CSVs, the figures.
ResourceEstimate estimate_pipeline_outputs(const PipelineSpec& spec, bool csv);

// A one-line description: "about 2.4 GB of memory, 1.7 GB of output and 3e12 operations".
std::string describe(const ResourceEstimate& estimate);

// Adds `part` to `total`.
void add(ResourceEstimate& total, const ResourceEstimate& part);
// `estimate` run `times` times one after the other (the same memory, the work
// times `times`); `field` ("--max-evaluations = 60") joins every driver.
ResourceEstimate repeated(ResourceEstimate estimate, int times, const std::string& field);

// Throws InputError naming the fields of the parts that drive it (those
// above a tenth of a limit) and the estimate when it exceeds `limits` and
// `allowed` is false (the rule names `allow_option`).
void enforce_limits(const ResourceEstimate& estimate, const ResourceLimits& limits, bool allowed,
                    const std::string& allow_option = "--allow-large-run");

}  // namespace yieldtrack::io
