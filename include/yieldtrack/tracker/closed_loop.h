// The closed loop of the controller (D_FF)-(D_CL) with a plant.
//
// FactoredPlant (plant.h): with theta~ = int_0^t (D - D*_plant) the output is
//   y(t) = exp(-theta~(t)) h(t),
// so the loop is the 3-state ODE (theta~, z1, z2):
//   theta~' = D - D*_plant,  z' = (z_dot),  D = sat(D_FF + z2 + gamma e),
//   e = ln h(t) - theta~ - ln y_ref(t),
// integrated by Dormand-Prince 5(4) with error control (steps never cross an
// output time; the step control resolves the kinks at saturation switches).
// Scaled quantities only: nothing overflows on long horizons.
// Sampled data (sample_period > 0): D is held over each period, theta~ is then
// exact (piecewise linear) and the observer is the exact ZOH discretisation.
//
// UpwindPlant: advanced step by step (dt <= cfl da, dividing the output
// step), the controller acting at every plant step (or at each sample).
//
// Thread safety: simulate_closed_loop keeps no state: a shared const FactoredPlant and reference
// may drive many loops on different threads at once; an UpwindPlant is advanced in place and must
// not be shared.
#pragma once

#include <vector>

#include <yieldtrack/model/reference.h>
#include <yieldtrack/tracker/controller.h>
#include <yieldtrack/tracker/plant.h>
#include <yieldtrack/tracker/upwind_plant.h>

namespace yieldtrack {

struct ClosedLoopOptions {
  double horizon = 20.0;
  double output_step = 0.01;
  double tolerance = 1e-11;  // DOPRI5 relative and absolute tolerance on (theta~, z)
};

struct ClosedLoopResult {
  std::vector<double> t, y, y_ref, dilution, z1, z2, log_error;
  std::vector<double> theta;        // int_0^t D
  std::vector<double> feedforward;  // D_FF(t)
  std::string plant;
  double plant_dilution = 0;  // D* of the simulated model (for identities and tests)
  long steps = 0, rejected_steps = 0, output_evaluations = 0;
};

// InputError for horizon <= 0, output_step <= 0 or > horizon, tolerance <= 0.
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
