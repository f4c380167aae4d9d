// The blocks that the scenario (verify-tracking, certify, tune) and the
// pipeline formats share: one reader each, so the same thing has the same
// keys in both formats.
//
//   "controller": {"gamma": 2, "l1": 4, "l2": 8, "observer_initial": [0, 0.5],
//                  "sample_period": 0}
//       (D_FF)-(D_CL); "observer_gains": [l1, l2] is an alias of l1, l2.
//   "initial_profile": "formula in a" | number | {"a": [...], "value": [...]}
//                      | {"formula": "..."} | {"equilibrium": y0},
//       each object form optionally with "make_compatible": true (A3 projection).
//   "simulation": {"plant": "characteristics" | "galerkin" | "upwind", "horizon": 20,
//                  "output_step": 0.01, "tolerance": 1e-11, "steps_per_age", "degree",
//                  "pairs", "basis", "cells", "cfl", "metrics_after": [0, 5, 10]}
//
// Free functions without state: safe to call from any thread.
#pragma once

#include <string>
#include <vector>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/tracker/scenario.h>

namespace yieldtrack::io {

// The plants every simulating command accepts.
const std::vector<std::string>& plant_names();
// Throws InputError(field, name, ...) unless `name` is one of plant_names().
const std::string& require_plant_name(const std::string& name, const std::string& field);

ControllerOptions parse_controller(const Json& json, const std::string& path);
// The controller block a user can paste into a scenario or a pipeline
// (gamma, l1, l2, observer_initial, sample_period): parse_controller reads it back.
Json controller_to_json(const ControllerOptions& controller);

// `model` is the simulated model: its constants may be used, tables lie in [0, A].
InitialProfileSpec parse_initial_profile(const Json& json, const AgeModel& model,
                                         const std::string& path);

// The simulation block, typed.
struct SimulationBlock {
  ClosedLoopOptions run;
  PlantSettings plant;
  MetricsOptions metrics;
  bool plant_given = false;  // "plant" was present
};

// `horizon_required`: the scenario needs a horizon, the pipeline defaults it.
SimulationBlock parse_simulation(const Json& json, const std::string& path, bool horizon_required);

// InputError at `path`.basis / `path`.pairs for an unknown basis or negative pairs.
void validate_galerkin(const GalerkinOptions& options, const std::string& path);

}  // namespace yieldtrack::io
