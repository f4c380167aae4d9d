// Planning yield references with Ipopt (docs/planner.md).
//
//   PlanRequest  what the user wants (the typed form of the plan JSON)
//   PlanOptions  how to solve (Ipopt tolerances, iterations, print level, derivative test)
//   plan_reference(request, D*, D_min, D_max, options) -> PlannedReference:
//                the B-spline reference v = ln y_ref and a PlanSummary with a
//                usable/not-usable verdict (Ceres-style one_line()/full_report()).
//
// Validity (ValidYref) with margin m for every D* in the robust interval
// [D*_lo, D*_hi]:  D*_hi - D_max + m <= v'(t) <= D*_lo - D_min - m  for all t,
// certified through the convex hull of the derivative coefficients. For a
// transition the planner first computes the shortest feasible duration
// (min_time under the same margin, bounds and slew), so a horizon that is too
// short is reported as "needs duration >= X" instead of an Ipopt failure.
//
// Thread safety: plan_reference may be called from many threads at once; every Ipopt solve holds
// one library-wide lock (Ipopt over the sequential MUMPS is not thread-safe), so the solves
// themselves run one at a time while everything else runs in parallel. The results are plain
// values.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/bspline_reference.h>
#include <yieldtrack/model/equilibrium_enclosure.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/uncertainty.h>
#include <yieldtrack/planner/plan_problem.h>

namespace yieldtrack {

enum class PlanKind { kTransition, kPeriodic };

struct PlanRequest {
  PlanKind kind = PlanKind::kTransition;
  // Duration (transition) or period (periodic). For min_time: the starting
  // guess, 0 for automatic.
  double horizon = 0.0;
  double from = 1.0, to = 1.0;  // transition end values of y_ref
  int knots = 16;               // number of equal knot intervals
  int degree = 3;               // 3 or 5
  PlanObjectiveType objective = PlanObjectiveType::kMargin;
  AgeFunction weight = AgeFunction::constant(1.0);  // w(t), yield/harvest
  AgeFunction demand;                               // d(t), demand
  double smoothness = 0.0;                          // weight of int v''^2 dt
  // Validity margin. For the margin objective it is the least margin accepted
  // (default 0); otherwise a constraint (default kDefaultMargin).
  std::optional<double> margin;
  std::optional<std::pair<double, double>> equilibrium_interval;  // [D*_lo, D*_hi]
  // Capacity bounds on y_ref; transitions default to [min(from,to), max(from,to)].
  std::optional<double> y_min, y_max;
  std::optional<double> slew;  // |v''| <= slew
  int points_per_span = 10;    // Gauss-Legendre nodes per knot span
  static constexpr double kDefaultMargin = 0.02;
};

struct PlanOptions {
  double tolerance = 1e-9;               // Ipopt tol
  int max_iterations = 500;              // Ipopt max_iter
  int print_level = 0;                   // Ipopt print_level
  std::string derivative_test = "none";  // "none", "first-order", "second-order"
  std::string output_file;               // Ipopt output_file (e.g. for the derivative test)
};

// InputError naming the field ("tolerance", "max_iterations", "print_level",
// "derivative_test") for options Ipopt cannot run with: tolerance finite and in
// [1e-14, 1) (below, Ipopt's steps underflow), max_iterations in [1, 100000],
// print_level in [0, 12], derivative_test one of the three names. plan_reference
// calls it; front ends call it first to name their options.
void validate(const PlanOptions& options);

struct PlanSummary {
  enum class Verdict { kUsable, kInfeasibleRequest, kSolverFailure };
  bool ok = false;
  Verdict verdict = Verdict::kSolverFailure;
  std::string status;   // Ipopt's status name ("Solve_Succeeded", ...) or "Infeasible_Request"
  std::string message;  // what happened, in words, with the fix where one exists
  int iterations = 0;   // Ipopt iterations (main solve)
  double seconds = 0;   // wall time of all solves
  std::string objective_name;  // "yield", "harvest", "demand", "margin", "min_time"
  double objective = 0;        // the objective's own value (no smoothness term)
  std::optional<double> objective_steady_state;  // best constant operation, same bounds
  double margin = 0;                        // min(D*_lo - D_min - sup v', D_max - D*_hi + inf v')
  double sup_ratio = 0;                     // exact sup of y_ref'/y_ref
  double inf_ratio = 0;                     // exact inf
  std::optional<double> shortest_duration;  // transitions: min_time under the same constraints
  double required_margin = 0;

  std::string one_line() const;
  std::string full_report() const;
  // Throws InputError (an infeasible request, naming the nearest feasible one)
  // or NumericalError (Ipopt failed) unless ok. Inline: readers and writers of
  // plan files (io/) use it without linking the planner.
  void require_usable() const {
    if (ok) return;
    if (verdict == Verdict::kInfeasibleRequest)
      throw InputError(shortest_duration ? "horizon" : "margin", "", message);
    throw NumericalError(message);
  }
};

struct PlannedReference {
  std::shared_ptr<const BsplineLogReference> reference;  // null unless summary.ok
  PlanSummary summary;
  double dilution = 1.0;  // nominal D*, for the sampled D_ref = D* - v'
  // A plan for an uncertainty box (planner/robust_plan.h): the box and the
  // proven D* range over it, the plan's equilibrium interval.
  std::optional<Uncertainty> uncertainty;
  std::optional<EquilibriumEnclosure> enclosure;
};

// Plans a reference for a plant with nominal equilibrium dilution D* and
// input bounds [D_min, D_max]. Bad requests throw InputError naming the
// plan-JSON field; solver trouble is reported in the summary (never thrown).
PlannedReference plan_reference(const PlanRequest& request, double dilution_nominal,
                                double dilution_min, double dilution_max,
                                const PlanOptions& options = {});

// The same for a model: D* from (LotkaSharpe), [D_min, D_max] its dilution
// bounds; A1, A2 and B1 are required first (model/standing_assumptions.h:
// InputError naming model or model.dilution_bounds). A robust
// equilibrium_interval must contain the model's D* (InputError otherwise).
PlannedReference plan_reference(const PlanRequest& request, const AgeModel& model,
                                const PlanOptions& options = {});

// The best constant operation y = const in [y_min, y_max] for the request's
// objective (closed form); nullopt for min_time.
std::optional<double> steady_state_objective(const PlanRequest& request, double dilution_nominal,
                                             double dilution_min, double dilution_max);

std::string objective_name(PlanObjectiveType type);

}  // namespace yieldtrack
