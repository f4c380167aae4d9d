// Membership of a reference in the class Y (ValidYref), assumption B2:
//   D* - D_max < v'(t) < D* - D_min  for all t >= 0,   v' = y_ref'/y_ref.
// The report gives sup and inf of v', the margins to both limits
//   margin_lower = D* - D_min - sup v',   margin_upper = D_max - D* + inf v'
// (the reference term of mu1(yref); docs/certificate.md), the time intervals where
// the class is violated, and t_crit, the first time after which the
// reference stays in the class (the paper's ramp: sup 2.5, t_crit 1.6).
//
// What is proven and what is only checked (`proven`, `checked_window`, `reason`):
//   proven for all t >= 0  when the reference certifies exact bounds
//       (a B-spline in ln y: its polynomial pieces, with the hold or the
//       repetition after the domain), or its tail is structural: constant
//       after a switch time or periodic (then one period, or [0, switch], is
//       all there is to check), or a violation was found (NOT in class is then
//       a fact);
//   checked on a window only  when the tail is unbounded (a formula with no
//       declared tail): no violation on [0, checked_until] does not mean y_ref
//       stays in Y afterwards (y = exp(0.001 t^2) leaves it at t = 250), so
//       in_class is false, proven is false and `reason` says why.
// The class also needs y_ref in C1 (its feedforward is y_ref'/y_ref): a
// reference whose v' jumps (YieldReference::smoothness_defect()) is NOT in
// class, with the defect as the reason.
//
// Method: when the reference certifies exact bounds (exact_log_derivative_range)
// they are used, and when they lie inside the limits they are the whole answer
// (nothing is sampled: no violation can exist); otherwise v' is sampled densely
// over one period (periodic), up to the switch time (constant after; the tail
// contributes v' = 0) or up to
// a horizon (unbounded; not exhaustive, the value at the horizon is noted),
// every local extremum is refined by Brent's method and every violation
// boundary by bisection. y_ref must be positive and finite (InputError).
//
// Thread safety: the checks keep no state and are safe to call from any thread; the reports are
// plain values.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <yieldtrack/model/reference.h>

namespace yieldtrack {

struct ValidityOptions {
  double horizon_for_unbounded = 100.0;  // checked interval for tails of kind kUnbounded
  int samples = 20000;                   // uniform samples on the checked interval
};

struct ValidityReport {
  bool in_class = false;
  double sup_ratio = 0, inf_ratio = 0;  // sup, inf of y_ref'/y_ref over t >= 0 (or checked part)
  double margin_lower = 0;              // D* - D_min - sup   (> 0 needed)
  double margin_upper = 0;              // D_max - D* + inf   (> 0 needed)
  double limit_lower = 0, limit_upper = 0;  // D* - D_max, D* - D_min
  // Closed intervals [start, end] where v' leaves the open box; end may be +inf.
  std::vector<std::pair<double, double>> violations;
  double t_crit = 0;         // 0 if in class; +inf if the violations never end
  bool exhaustive = false;   // true when the whole half-line t >= 0 was covered
  double checked_until = 0;  // end of the sampled interval
  // The verdict (in class or not) holds for every t >= 0; false when the
  // reference was only checked on checked_window and no violation was found.
  bool proven = false;
  // The times the verdict covers: [0, +inf] when proven for all t, else [0, checked_until].
  std::pair<double, double> checked_window{0.0, 0.0};
  std::string reason;   // why not in class or why not proven; empty when in class (proven)
  std::string message;  // one line, with the numbers
};

// The whole check. Thread-safe for distinct or const references (no shared state).
ValidityReport check_validity(const YieldReference& reference, double equilibrium_dilution,
                              double dilution_min, double dilution_max,
                              const ValidityOptions& options = {});

}  // namespace yieldtrack
