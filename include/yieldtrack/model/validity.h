// Membership of a reference in the class Y (ValidYref), assumption B2:
//   D* - D_max < v'(t) < D* - D_min  for all t >= 0,   v' = y_ref'/y_ref.
// The report gives sup and inf of v', the margins to both limits
//   margin_lower = D* - D_min - sup v',   margin_upper = D_max - D* + inf v'
// (the reference term of mu1(yref); docs/certificate.md), the time intervals where
// the class is violated, and t_crit, the first time after which the
// reference stays in the class (the paper's ramp: sup 2.5, t_crit 1.6).
//
// What is proven and what is only checked (`proven`, `checked_window`, `reason`, `method`):
//   proven for all t >= 0  when the reference certifies exact bounds
//       (ramp, constant, polynomial transition, a B-spline in ln y: its
//       polynomial pieces, with the hold or the repetition after the domain);
//       or its tail is structural (constant after a switch time T: [0, T] and
//       v' = 0 after; periodic: one period [0, P]) and it has interval
//       enclosures (a formula, paper_periodic: YieldReference::
//       log_derivative_enclosure()), and interval branch and bound on its tree
//       (model/log_derivative_bounds.h) bounds sup and inf of v' inside the
//       limits; or a violation was found (NOT in class is then a fact);
//   not proven  when the branch and bound spends its budget before the class
//       is decided (the report gives the brackets of sup and inf reached), when
//       the reference has no enclosure (a callable: v' is only sampled, a value
//       between samples is not seen), or when the tail is unbounded (a formula
//       with no declared tail): no violation on [0, checked_until] does not
//       mean y_ref stays in Y afterwards (y = exp(0.001 t^2) leaves it at
//       t = 250). Then in_class is false, proven is false and `reason` says
//       what was checked.
// The class also needs y_ref in C1 (its feedforward is y_ref'/y_ref): a
// reference whose v' jumps (YieldReference::smoothness_defect()) is NOT in
// class, with the defect as the reason.
//
// Method: exact bounds (exact_log_derivative_range) are used when the
// reference has them, and when they lie inside the limits they are the whole
// answer; otherwise, with a structural tail and enclosures, the branch and
// bound gives sup_ratio and inf_ratio (the proven upper end of the bracket of
// sup v' and lower end of that of inf v'; the ends reached when not proven).
// In every case but the exact one v' is also sampled densely over the
// checked interval (one period, [0, T], or [0, horizon] for an unbounded
// tail, where the value at the horizon is noted), every local extremum
// refined by Brent's method and every violation boundary by bisection: the
// samples locate the violations. y_ref must be positive and finite (InputError).
//
// Thread safety: the checks keep no state and are safe to call from any thread; the reports are
// plain values.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <yieldtrack/model/log_derivative_bounds.h>
#include <yieldtrack/model/reference.h>

namespace yieldtrack {

struct ValidityOptions {
  double horizon_for_unbounded = 100.0;  // checked interval for tails of kind kUnbounded
  int samples = 20000;                   // uniform samples on the checked interval
  LogDerivativeBoundOptions bounds;      // the branch and bound (structural tails, enclosures)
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
  // How sup and inf were found: "interval branch and bound on the formula tree, N boxes",
  // "exact bounds of the reference", "sampled at N points (not a proof)".
  std::string method;
  int boxes = 0;  // cell enclosures of the branch and bound (0 without it)
  // Brackets [lo, hi] of sup v' and inf v' from the branch and bound (both ends proven;
  // hi of the sup or lo of the inf infinite when a cell stayed unresolved); with exact
  // bounds both ends are the exact value; from samples only, [value found, +-inf].
  std::pair<double, double> sup_bracket{0.0, 0.0}, inf_bracket{0.0, 0.0};
};

// The whole check. Thread-safe for distinct or const references (no shared state).
ValidityReport check_validity(const YieldReference& reference, double equilibrium_dilution,
                              double dilution_min, double dilution_max,
                              const ValidityOptions& options = {});

}  // namespace yieldtrack
