// An open-loop schedule in place of the feedback law: the pump follows a
// planned dilution programme D_ol(t), clipped to [D_min, D_max], whatever the
// plant does. The schedule is a formula in t, a table (t_i, D_i) interpolated
// piecewise linearly, or the reference's own dilution
//   D_ref(t) = D*_planning - y_ref'(t) / y_ref(t)        (D_FF) shifted by D*,
// which tracks y_ref exactly when the plant is the planning model and starts
// on y_ref(0) x*. The observer (z_dot) still runs on the measurements, driven
// by the applied D, so z2 is an estimate of the plant's D* even in open loop.
// Thread-safety: value types (an AgeFunction is immutable and shareable).
#pragma once

#include <optional>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/reference.h>

namespace yieldtrack {

struct OpenLoopOptions {
  std::optional<AgeFunction> dilution;  // D_ol(t); empty with from_reference until resolved
  bool from_reference = false;          // D_ol = D_ref of the planning model
};

// D_ref(t) = planning_dilution - y_ref'/y_ref as a function of t (keeps the
// reference alive).
AgeFunction reference_dilution(ReferencePtr reference, double planning_dilution);

struct ControllerOptions;
// `controller` with a "reference" schedule resolved (unchanged otherwise).
ControllerOptions resolve_open_loop(const ControllerOptions& controller, ReferencePtr reference,
                                    double planning_dilution);

}  // namespace yieldtrack
