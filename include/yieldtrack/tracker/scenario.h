// A tracking scenario, typed (io/scenario_json.h parses the JSON form):
// the planning model (whose D* and dilution bounds define the validity class
// and the controller's saturation), optionally a different plant model that
// is actually simulated, the initial profile, the reference, the controller,
// and the simulation settings with each plant's own options.
//
// Thread safety: Scenario is a value whose functions and references are immutable; safe to share
// read-only between threads.
#pragma once

#include <optional>
#include <string>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/reference.h>
#include <yieldtrack/model/uncertainty.h>
#include <yieldtrack/model/validity.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/controller.h>
#include <yieldtrack/tracker/galerkin_plant.h>
#include <yieldtrack/tracker/metrics.h>
#include <yieldtrack/tracker/upwind_plant.h>

namespace yieldtrack {

// x0: a function of age, or y0 x* of the simulated model ({"equilibrium": y0}).
struct InitialProfileSpec {
  std::optional<AgeFunction> function;  // empty: equilibrium profile
  double equilibrium_output = 1.0;      // y0 when `function` is empty
  bool make_compatible = false;         // project the function onto A3 first
};

struct PlantSettings {
  std::string plant = "characteristics";  // "characteristics" | "galerkin" | "upwind"
  CharacteristicsOptions characteristics;
  GalerkinOptions galerkin;
  UpwindOptions upwind;
};

struct Scenario {
  AgeModel model;                       // planning model
  std::optional<AgeModel> plant_model;  // simulated model; the planning model if empty
  InitialProfileSpec initial_profile;
  ReferencePtr reference;
  ControllerOptions controller;
  ClosedLoopOptions simulation;
  PlantSettings plant;
  MetricsOptions metrics;
  ValidityOptions validity;
  bool allow_invalid_reference = false;
  // The plants of this box (certify: tracker/robust_certificate.h); the
  // simulated model with other values of some constants.
  std::optional<Uncertainty> uncertainty;

  const AgeModel& simulated_model() const { return plant_model ? *plant_model : model; }
};

}  // namespace yieldtrack
