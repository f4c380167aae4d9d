// The JSON of the loop around the plant: open-loop schedules, the sensor, the
// pump, and what the plant produced.
//   "controller": {"type": "open_loop",
//                  "dilution": "1 + 0.1*sin(t)" | {"t": [...], "D": [...]} | "reference"}
//   "measurement": {"noise": {"relative_sd": 0.02, "seed": 1}, "delay": 0.1,
//                   "sample_period": 0.05}      (sample_period: the controller's)
//   "actuator": {"slew": 0.5, "time_constant": 0.01}
//   "production": {"weight": "<w(t)>", "demand": "<d(t)>",
//                  "bounds": {"y_min": 1, "y_max": 3}}   (the plan format's keys)
// Result JSON: "production": {"harvest", "revenue", "demand_misfit",
// "capacity_violations": [[t0, t1], ...]} (null where not applicable) and
// "loop": {"controller", "measurement", "actuator", "metrics_against"}.
// Thread-safety: pure functions.
#pragma once

#include <string>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/model/age_function.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/production.h>

namespace yieldtrack::io {

// The scenario's "controller" block: the feedback keys (io/scenario_blocks.h)
// plus "type" and, for open_loop, "dilution".
ControllerOptions parse_loop_controller(const Json& json, const Constants& constants);
// The open-loop schedule ("dilution" of an open-loop controller at `path`).
OpenLoopOptions parse_open_loop_dilution(const Json& json, const std::string& path,
                                         const Constants& constants);
// Sets options.measurement and, from "sample_period", controller.sample_period
// (InputError when the controller block sets a different period).
void parse_measurement(const Json& json, ClosedLoopOptions& options, ControllerOptions& controller);
ActuatorOptions parse_actuator(const Json& json);
ProductionOptions parse_production(const Json& json, const Constants& constants);

Json production_to_json(const ProductionReport& report);
Json loop_to_json(const ControllerOptions& controller, const ClosedLoopOptions& options);

}  // namespace yieldtrack::io
