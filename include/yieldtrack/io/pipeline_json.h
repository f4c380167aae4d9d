// The pipeline JSON format (`yieldtrack pipeline PIPELINE.json --out-dir DIR`):
// {
//   "plan": <plan object (the plan-reference format)> | "plan.json",
//   "initial_profile": "exp(-1.3*a)" | {"a": [...], "value": [...]},   x0(a), A3 checked
//   "project_initial_profile": false,     use the compatible projection if x0 violates A3
//   "controller": {"gamma": 2, "l1": 4, "l2": 8, "observer_initial": [0, 0.5],
//                  "sample_period": 0},   (D_FF)-(D_CL); observer_initial[1] guesses D*
//   "simulation": {"horizon": 20, "output_step": 0.01, "tolerance": 1e-11},
//   "plants": ["galerkin", "characteristics"],
//   "galerkin": {"basis": "paper" | "modal", "pairs": 2},
//   "certificate": {"target_fraction": 0.9}
// }
// Only "plan" is required. A path is relative to the pipeline file's folder.
// The plant is the plan's model (the controller needs only D_min, D_max).
// Unknown keys are errors naming their JSON path.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/io/plan_json.h>
#include <yieldtrack/model/age_function.h>
#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/controller.h>
#include <yieldtrack/tracker/galerkin_plant.h>

namespace yieldtrack::io {

struct PipelineSpec {
  std::string source;  // where the spec came from (for the summary)
  PlanSpec plan;       // the plan's model (also the simulated plant) and request
  PlanOptions plan_options;
  AgeFunction initial_profile;           // x0
  bool project_initial_profile = false;  // make x0 compatible (A3) instead of rejecting it
  ControllerOptions controller;
  ClosedLoopOptions simulation;
  std::vector<std::string> plants{"galerkin", "characteristics"};
  GalerkinOptions galerkin;
  CharacteristicsOptions characteristics;
  CertificateOptions certificate;
};

// `base_dir` resolves relative paths; `source` is recorded in the spec.
PipelineSpec parse_pipeline(const Json& json, const std::filesystem::path& base_dir,
                            const std::string& source);
PipelineSpec load_pipeline_file(const std::filesystem::path& file);

}  // namespace yieldtrack::io
