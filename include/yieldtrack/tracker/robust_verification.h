// The closed loop over an uncertainty box (docs/design_loop.md): the
// scenario's reference and controller run on each plant theta of the box's
// sample (box_plants: the vertices and seeded interior plants), the plant
// being the scenario's simulated model with theta's constants and the
// controller's model unchanged. Reported over the plants: the largest final
// |ln(y/y_ref)|, the latest settling time (or how many never settle), the
// longest time outside the capacity bounds, the range of the harvest
// int D y dt, how many plants have the reference in class Y for their D*,
// and the band of the output over the plants on the run's output times,
//   y_min(t_k) = min_theta y(t_k; theta),   y_max(t_k) = max_theta y(t_k; theta)
// (the per-plant trajectories are folded into it as they finish and not kept).
// A sample: it says what was run, it proves nothing between the plants (a
// plant of the box that was not run may leave the band).
//
// Thread safety: verify_over_box keeps no state and may be called from any
// thread; it runs the plants on its own threads.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/model/uncertainty.h>
#include <yieldtrack/tracker/robust_certificate.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack {

struct BoxPlantRun {
  Constants at;                         // theta
  double final_error = 0;               // |ln(y/y_ref)| at the end of the run
  std::optional<double> settling_time;  // none: it never settles
  double time_outside_capacity = 0;     // total time outside [y_min, y_max] (0 without bounds)
  double harvest = 0;                   // int_0^T D y dt
  bool in_class = false;                // the reference in class Y for this plant's D*
};

struct RobustVerification {
  int plants = 0;
  int in_class = 0;
  double worst_final_error = 0;
  Constants worst_final_at;
  std::optional<double> worst_settling_time;  // over the plants that settle
  int never_settled = 0;
  double worst_time_outside_capacity = 0;
  double harvest_lo = 0, harvest_hi = 0;
  std::vector<BoxPlantRun> each;  // in the order of box_plants()
  // The band of y over the plants run: y_min[k] <= y(t[k]; theta) <= y_max[k]
  // for every plant of `each`, t the output times every plant's run shares.
  std::vector<double> t, y_min, y_max;
  std::string message;
};

// The runs (verify_tracking on each plant, in parallel); InputError naming
// the plant for a plant that cannot be run (A1, B1, ...); NumericalError if
// two plants' runs end on different output times (no common band).
RobustVerification verify_over_box(const Scenario& scenario, const Uncertainty& uncertainty,
                                   const BoxSampleOptions& sample = {});

}  // namespace yieldtrack
