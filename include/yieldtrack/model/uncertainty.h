// An uncertainty box Theta = [lo_1, hi_1] x ... x [lo_n, hi_n] over some
// constants theta_i of a model: every plant with theta in Theta is one the
// user cannot rule out (docs/design_loop.md). Constants not named keep their
// values (a calibrated constant keeps its calibrated value).
//
// The box comes from the user's intervals ("constants") or from the
// identification command's result ("fit": the 95 % intervals of its
// estimates, or their profile-likelihood intervals where both ends exist;
// `intervals` says which was used for each constant).
//
// Thread safety: Uncertainty is a plain value, safe to share read-only; the
// functions keep no state and are safe to call from any thread.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <yieldtrack/expr/expression.h>
#include <yieldtrack/model/age_model.h>

namespace yieldtrack {

struct UncertainInterval {
  double lo = 0, hi = 0;
};

struct Uncertainty {
  std::map<std::string, UncertainInterval> constants;  // theta_i -> [lo_i, hi_i]
  std::string source = "constants";                    // "constants" or "fit"
  std::string fit;                                     // the fit result file, as written
  double level = 0.95;                                 // the intervals' level (source "fit")
  // Which interval of the fit result gave each constant's range:
  // "profile_interval_95" or "interval_95" (source "fit" only).
  std::map<std::string, std::string> intervals;
  std::string path = "uncertainty";  // JSON path of the block, for error messages
};

// InputError naming `uncertainty.path`.constants.<name> (or .fit for a box
// from a fit result) unless: the box is not empty; each interval is finite
// with lo <= hi; each name is a constant of the model used by mu, k or p;
// no name is the constant the model calibrates; each interval contains the
// model's value of its constant; at most 10 constants (2^10 vertices).
void validate(const Uncertainty& uncertainty, const AgeModel& model);

// The box as interval values of the named constants (expr/expression.h).
ConstantIntervals box_intervals(const Uncertainty& uncertainty);

// The plant theta: the model with the given constants replaced (each
// formula's tree recompiled with the new values; tables unchanged).
AgeModel model_at(const AgeModel& model, const Constants& values);

// The plant at the box's centre: each constant at the middle of its interval.
Constants box_centre(const Uncertainty& uncertainty);

// The 2^n vertices of the box, the first constant varying slowest.
std::vector<Constants> box_vertices(const Uncertainty& uncertainty);

// "k0 in [1.9, 2.1], mu in [0.08, 0.12]" (with the symbol ∈).
std::string box_text(const Uncertainty& uncertainty);
// "k0 = 1.9, mu = 0.12" for the constants of the box in `values`.
std::string plant_text(const Uncertainty& uncertainty, const Constants& values);

}  // namespace yieldtrack
