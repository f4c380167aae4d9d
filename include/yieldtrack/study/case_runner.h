// One case of a sweep: the base with the case's values substituted, read as
// a scenario (then verify_tracking), a pipeline (plan_reference, then
// verify_tracking on the exact plant) or a fit (identify/fit.h), in-process
// and without files. A case
// that fails is a result too: its status is the exit class of the error
// ("input_error" for exit 2, "numerical_error" for exit 1) with the message.
//
// Metrics (the result JSON's names, certificate ones prefixed):
//   converged                   the run settled (settling_time_1_percent exists)
//   settling_time_1_percent     last time |y/y_ref - 1| left the 1 % band
//   max_abs_log_error           max_t |ln(y/y_ref)|
//   final_abs_log_error         |ln(y/y_ref)| at the horizon
//   integral_squared_log_error  int ln(y/y_ref)^2 dt
//   saturation_fraction         fraction of the horizon with D at a bound
//   decay_rate                  fitted r in |e| ~ C e^{-r t}
//   certificate.valid, certificate.rate (L), certificate.binding    with "certify"
//   robust_certified, robust_plants, robust_worst_rate     a base with an "uncertainty" box:
//                               certify_over_box on the case (VALID plants of all, least L)
//   plan.ok, plan.objective, plan.margin, plan.duration              pipelines
//   fit.converged, fit.residual_sd, fit.equilibrium_dilution(_se),
//   estimate.<name>.value, estimate.<name>.standard_error            fits (no tracking metrics)
//
// Thread safety: run_case may be called from many threads at once with one
// shared PlantCache.
#pragma once

#include <string>
#include <vector>

#include <yieldtrack/study/plant_cache.h>
#include <yieldtrack/study/sweep_spec.h>

namespace yieldtrack::study {

struct CaseResult {
  long index = 0;
  std::vector<Json> values;  // one per varied parameter
  std::string status;        // "ok", "input_error", "numerical_error"
  std::string message;       // the error, or the warnings joined by "; "
  Json metrics = Json::object();
};

// The metric columns of a spec, in output order.
std::vector<std::string> metric_names(const SweepSpec& spec);

// The base with `values` at the parameters' paths.
Json case_json(const SweepSpec& spec, const std::vector<Json>& values);

CaseResult run_case(const SweepSpec& spec, long index, const std::vector<Json>& values,
                    PlantCache& plants);

}  // namespace yieldtrack::study
