// The pipeline JSON format (`yieldtrack pipeline PIPELINE.json --out-dir DIR`):
// {
//   "plan": <plan object (the plan-reference format)> | "plan.json",
//   "plant_model": "model.json" | {...},   optional, the simulated model (default: the plan's)
//   "initial_profile": ...,    x0(a), the scenario's block (io/scenario_blocks.h); default 1
//   "controller": {...},       the scenario's block: gamma, l1, l2, observer_initial, ...
//   "simulation": {...},       the scenario's block; "horizon" defaults to 20
//   "plants": ["galerkin", "characteristics"],   any of characteristics, galerkin, upwind
//   "certificate": {"target_fraction": 0.9},
//   "uncertainty": {...}       optional, the box (io/uncertainty_json.h) in place of the
//                              plan's: the plan is planned over it and its plants are
//                              certified and run (workflow/pipeline.h)
// }
// Aliases kept for existing files:
//   "project_initial_profile": true  is  "initial_profile": {..., "make_compatible": true}
//   "galerkin": {"basis", "pairs"}   is  "simulation": {"basis", "pairs"}
//   "simulation": {"plant": P}       is  "plants": [P]
// Only "plan" is required. A path is relative to the pipeline file's folder.
// The controller needs only D_min, D_max of the plan's model.
// Unknown keys, duplicate plants and keys given twice (under a name and its
// alias) are errors naming their JSON path.
// PipelineSpec is a plain value: safe to share read-only between threads.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/io/plan_json.h>
#include <yieldtrack/io/scenario_blocks.h>
#include <yieldtrack/model/age_function.h>
#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/controller.h>
#include <yieldtrack/tracker/galerkin_plant.h>

namespace yieldtrack::io {

struct PipelineSpec {
  std::string source;  // where the spec came from (for the summary)
  PlanSpec plan;       // the plan's model and request; plan.uncertainty: the pipeline's box
  PlanOptions plan_options;
  std::optional<AgeModel> plant_model;  // the simulated model; the plan's model if empty
  InitialProfileSpec initial_profile;   // x0 (default 1), make_compatible: project onto A3
  ControllerOptions controller;
  ClosedLoopOptions simulation;
  PlantSettings plant_options;  // each plant's options (plant_options.plant is not used)
  MetricsOptions metrics;
  std::vector<std::string> plants{"galerkin", "characteristics"};
  CertificateOptions certificate;

  const AgeModel& simulated_model() const { return plant_model ? *plant_model : plan.model; }
};

// `base_dir` resolves relative paths; `source` is recorded in the spec.
// `check_request`: as for parse_plan (io/plan_json.h), for the plan inside.
PipelineSpec parse_pipeline(const Json& json, const std::filesystem::path& base_dir,
                            const std::string& source, bool check_request = true);
PipelineSpec load_pipeline_file(const std::filesystem::path& file);

}  // namespace yieldtrack::io
