// The closed loop of the controller (D_FF)-(D_CL) with a plant.
//
// FactoredPlant (plant.h): with theta~ = int_0^t (D - D*_plant) the output is
//   y(t) = exp(-theta~(t)) h(t),
// so the loop is the 3-state ODE (theta~, z1, z2):
//   theta~' = D - D*_plant,  z' = (z_dot),  D = sat(D_FF + z2 + gamma e),
//   e = ln h(t) - theta~ - ln y_ref(t),
// integrated by Dormand-Prince 5(4) with error control. The steps are chosen
// by the error control alone, not by the output grid: outputs come from the
// method's free 4th-order dense output, and the step control resolves the
// kinks at saturation switches (rejected steps). Steps land exactly on the
// sampling instants, on the breakpoints of an open-loop table, and on t = delay.
// Scaled quantities only: nothing overflows on long horizons.
// Sampled data (sample_period > 0): D is held over each period, theta~ is then
// piecewise linear (integrated exactly) and the observer is the exact ZOH
// discretisation, updated at each sampling instant.
// Sensor (tracker/measurement.h): a measurement delay reads theta~(t - delay)
// from the dense output of past steps (a DDE: steps never exceed the delay in
// continuous time), noise is drawn per sample from the run's own generator.
// Actuator (tracker/actuator.h): the applied D is a fourth state.
// Production (tracker/production.h): int D y, int w D y, int (D y - d)^2 are
// further states under the same error control.
// All series are the noise-free truth; the controller's view is not recorded.
//
// UpwindPlant: advanced step by step (dt <= cfl da, dividing the output
// step), the controller acting at every plant step (or at each sample); the
// plain feedback law or an open-loop schedule, with an ideal sensor and pump.
//
// Thread safety: simulate_closed_loop keeps no state: a shared const FactoredPlant and reference
// may drive many loops on different threads at once; an UpwindPlant is advanced in place and must
// not be shared.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/model/reference.h>
#include <yieldtrack/tracker/actuator.h>
#include <yieldtrack/tracker/controller.h>
#include <yieldtrack/tracker/measurement.h>
#include <yieldtrack/tracker/plant.h>
#include <yieldtrack/tracker/production.h>
#include <yieldtrack/tracker/upwind_plant.h>

namespace yieldtrack {

struct ClosedLoopOptions {
  ClosedLoopOptions(double horizon_ = 20.0, double output_step_ = 0.01, double tolerance_ = 1e-11)
      : horizon(horizon_), output_step(output_step_), tolerance(tolerance_) {}
  double horizon = 20.0;
  double output_step = 0.01;
  double tolerance = 1e-11;  // DOPRI5 relative and absolute tolerance on (theta~, z)
  MeasurementOptions measurement;
  ActuatorOptions actuator;
  ProductionOptions production;  // price and demand for the production integrals
};

struct ClosedLoopResult {
  std::vector<double> t, y, y_ref, dilution, z1, z2, log_error;
  std::vector<double> theta;        // int_0^t D
  std::vector<double> feedforward;  // D_FF(t)
  std::string plant;
  double plant_dilution = 0;  // D* of the simulated model (for identities and tests)
  long steps = 0, rejected_steps = 0, output_evaluations = 0;
  double harvest = 0;                            // int_0^T D y dt
  std::optional<double> revenue, demand_misfit;  // with a price / a demand
};

// InputError for horizon <= 0, output_step <= 0 or > horizon, a tolerance
// outside [kMinimumLoopTolerance, 0.01), and for bad measurement or actuator settings.
inline constexpr double kMinimumLoopTolerance = 1e-14;
void validate_closed_loop(const ClosedLoopOptions& options);

ClosedLoopResult simulate_closed_loop(const FactoredPlant& plant, const YieldReference& reference,
                                      const ControllerOptions& controller,
                                      const DilutionBounds& bounds,
                                      const ClosedLoopOptions& options);

// `plant` is advanced in place from its current state (time 0 expected).
ClosedLoopResult simulate_closed_loop(UpwindPlant& plant, const YieldReference& reference,
                                      const ControllerOptions& controller,
                                      const DilutionBounds& bounds,
                                      const ClosedLoopOptions& options);

}  // namespace yieldtrack
