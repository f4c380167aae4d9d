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
//   plan             k knots, s spans' quadrature nodes: memory ~ 8 (k s)^2, work ~ 100 (k s)^2.
// Limits (ResourceLimits): 1 GB of memory and 1e10 operations (about a minute).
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
};

struct ResourceEstimate {
  double memory_bytes = 0;
  double work = 0;                      // elementary operations
  std::vector<ResourceDriver> drivers;  // the parts, each with its inputs
};

struct ResourceLimits {
  double memory_bytes = 1e9;
  double work = 1e10;
  double progress_work = 1e8;  // runs above this report progress on stderr
};

ResourceEstimate estimate_scenario(const Scenario& scenario);
ResourceEstimate estimate_pipeline(const PipelineSpec& spec);
ResourceEstimate estimate_plan(const PlanSpec& spec, int samples);

// A one-line description: "about 2.4 GB of memory and 3e12 operations".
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
