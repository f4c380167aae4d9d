#include <algorithm>
#include <cmath>
#include <sstream>

#include "planner/ipopt_adapter.h"
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/quadrature.h>
#include <yieldtrack/model/standing_assumptions.h>
#include <yieldtrack/planner/planner.h>

namespace yieldtrack {

namespace {

// The request with defaults resolved and every rule checked.
struct Resolved {
  bool transition = true;
  double y_min = 0, y_max = 0;
  double margin = 0;
  double d_lo = 0, d_hi = 0;            // robust interval for D*
  double slope_lo0 = 0, slope_hi0 = 0;  // validity box without margin
  double slope_lo = 0, slope_hi = 0;    // with margin
};

std::string interval_text(double a, double b) {
  std::string text(1, '[');
  text.append(format_number(a)).append(", ").append(format_number(b)).push_back(']');
  return text;
}

void check_shape(const PlanRequest& r, bool transition) {
  if (r.degree != 3 && r.degree != 5)
    throw InputError("degree", std::to_string(r.degree), "must be 3 or 5");
  if (r.knots < 1 || r.knots > 2000)
    throw InputError("knots", std::to_string(r.knots), "must be an integer in [1, 2000]");
  if (transition && r.knots + r.degree < 6)
    throw InputError("knots", std::to_string(r.knots),
                     "too few for degree " + std::to_string(r.degree) +
                         " and the end conditions (v, v', v'' fixed at both ends need " +
                         std::to_string(6 - r.degree) + " knot intervals or more)");
  if (!transition && r.knots < r.degree + 1)
    throw InputError("knots", std::to_string(r.knots),
                     "a periodic degree-" + std::to_string(r.degree) + " spline needs at least " +
                         std::to_string(r.degree + 1) + " knot intervals");
  const bool min_time = r.objective == PlanObjectiveType::kMinTime;
  if (!std::isfinite(r.horizon) || r.horizon < 0 || (!min_time && r.horizon == 0))
    throw InputError("horizon", format_number(r.horizon),
                     min_time ? "must be >= 0 (0: automatic starting guess)"
                              : "must be a positive duration or period");
  if (!transition && (min_time || r.objective == PlanObjectiveType::kMargin))
    throw InputError("objective.type", objective_name(r.objective),
                     "is for transitions; a periodic plan takes yield, harvest or demand");
  if (!(r.smoothness >= 0) || !std::isfinite(r.smoothness))
    throw InputError("smoothness", format_number(r.smoothness), "must be >= 0");
  if (r.slew && (!(*r.slew > 0) || !std::isfinite(*r.slew)))
    throw InputError("slew", format_number(*r.slew), "must be positive");
}

Resolved resolve(const PlanRequest& r, double d_star, double d_min, double d_max) {
  Resolved s;
  s.transition = r.kind == PlanKind::kTransition;
  check_shape(r, s.transition);
  if (const AssumptionCheck a2 = check_a2(d_min, d_max); !a2.ok)
    throw InputError("model.dilution_bounds", interval_text(d_min, d_max), a2.message);
  if (s.transition) {
    if (!(r.from > 0) || !std::isfinite(r.from))
      throw InputError("from", format_number(r.from), "must be positive");
    if (!(r.to > 0) || !std::isfinite(r.to))
      throw InputError("to", format_number(r.to), "must be positive");
    if (r.objective == PlanObjectiveType::kMinTime && r.from == r.to)
      throw InputError("to", format_number(r.to), "min_time needs from != to");
  } else if (!r.y_min || !r.y_max) {
    throw InputError("bounds", "", "a periodic plan needs both y_min and y_max");
  }
  s.y_min = r.y_min.value_or(std::min(r.from, r.to));
  s.y_max = r.y_max.value_or(std::max(r.from, r.to));
  if (!(s.y_min > 0) || !std::isfinite(s.y_min))
    throw InputError("bounds.y_min", format_number(s.y_min), "must be positive");
  if (!(s.y_max >= s.y_min) || !std::isfinite(s.y_max))
    throw InputError("bounds", interval_text(s.y_min, s.y_max),
                     "empty or inverted interval: need 0 < y_min <= y_max");
  if (s.transition) {
    for (auto [name, value] : {std::pair{"from", r.from}, std::pair{"to", r.to}})
      if (value < s.y_min || value > s.y_max)
        throw InputError(name, format_number(value),
                         "outside the capacity bounds " + interval_text(s.y_min, s.y_max));
  }
  const bool margin_objective = r.objective == PlanObjectiveType::kMargin;
  s.margin = r.margin.value_or(margin_objective ? 0.0 : PlanRequest::kDefaultMargin);
  if (!(s.margin >= 0) || !std::isfinite(s.margin))
    throw InputError("margin", format_number(s.margin), "must be >= 0");
  s.d_lo = s.d_hi = d_star;
  if (r.equilibrium_interval) {
    std::tie(s.d_lo, s.d_hi) = *r.equilibrium_interval;
    if (!(s.d_lo <= s.d_hi) || !std::isfinite(s.d_lo) || !std::isfinite(s.d_hi))
      throw InputError("equilibrium_interval", interval_text(s.d_lo, s.d_hi),
                       "empty or inverted interval: need D*_lo <= D*_hi");
    if (!(s.d_lo <= d_star && d_star <= s.d_hi))
      throw InputError("equilibrium_interval", interval_text(s.d_lo, s.d_hi),
                       "excludes the model's own D* = " + format_number(d_star) +
                           ": the robust interval is the range D* may take, so it must "
                           "contain the nominal D*");
  }
  s.slope_lo0 = s.d_hi - d_max, s.slope_hi0 = s.d_lo - d_min;
  s.slope_lo = s.slope_lo0 + s.margin, s.slope_hi = s.slope_hi0 - s.margin;
  if (!(s.slope_lo < 0 && s.slope_hi > 0)) {
    const std::string field = r.equilibrium_interval ? "equilibrium_interval" : "margin";
    const std::string value =
        r.equilibrium_interval ? interval_text(s.d_lo, s.d_hi) : format_number(s.margin);
    throw InputError(field, value,
                     "leaves no admissible slope: the box D*_hi - D_max + margin <= v' <= "
                     "D*_lo - D_min - margin is " +
                         interval_text(s.slope_lo, s.slope_hi) +
                         " and must contain 0 strictly (D_min = " + format_number(d_min) +
                         ", D_max = " + format_number(d_max) + ")");
  }
  return s;
}

IpoptSettings settings_from(const PlanOptions& o) {
  IpoptSettings s;
  s.tolerance = o.tolerance;
  s.max_iterations = o.max_iterations;
  s.print_level = o.print_level;
  s.derivative_test = o.derivative_test;
  s.output_file = o.output_file;
  return s;
}

// Which limit a failed solve hit and what to change.
std::string solver_failure_hint(const std::string& status, const IpoptSettings& settings) {
  if (status == "Maximum_Iterations_Exceeded")
    return ": the iteration limit max_iterations = " + std::to_string(settings.max_iterations) +
           " was hit; raise it (plan-reference --max-iterations, Python max_iterations) or "
           "loosen tolerance";
  if (status == "Maximum_CpuTime_Exceeded" || status == "Maximum_WallTime_Exceeded")
    return ": the time limit was hit; loosen tolerance or use fewer knots";
  return "; try another tolerance, fewer knots or a smaller margin";
}

// A smooth monotone start from ln(from) to ln(to) at the Greville abscissae.
Eigen::VectorXd transition_start(const BsplineBasis& basis, double a, double b) {
  const int k = basis.degree();
  Eigen::VectorXd p(basis.num_parameters());
  for (int i = 0; i < p.size(); ++i) {
    const double s = basis.knots().segment(i + 1, k).mean() / basis.domain_end();
    p[i] = a + (b - a) * s * s * s * (10 - 15 * s + 6 * s * s);
  }
  return p;
}

// Ipopt may relax constraint bounds by ~1e-8 (bound_relax_factor); planning
// inside a box shrunk by this much keeps the certified margin >= the request.
constexpr double kSafety = 1e-7;

PlanProblemSpec base_spec(const PlanRequest& r, const Resolved& s, double d_star) {
  PlanProblemSpec spec;
  spec.objective = r.objective;
  spec.dilution = d_star;
  spec.slope_lower = s.slope_lo + kSafety, spec.slope_upper = s.slope_hi - kSafety;
  spec.slew = r.slew;
  spec.log_lower = std::log(s.y_min), spec.log_upper = std::log(s.y_max);
  if (s.transition) spec.log_ends = std::make_pair(std::log(r.from), std::log(r.to));
  spec.smoothness = r.smoothness;
  spec.weight = r.weight, spec.demand = r.demand;
  spec.points_per_span = r.points_per_span;
  return spec;
}

// min_time is a linear program in (p, T) (without slew and smoothness), started
// inside its bounds: a barrier parameter of 1e-2 instead of Ipopt's 0.1 at the
// start saves two of nine iterations on the 16-knot start-up (same T to 1e-11).
IpoptSettings min_time_settings(IpoptSettings settings) {
  settings.barrier_init = 1e-2;
  return settings;
}

struct MinTime {
  IpoptOutcome outcome;
  double duration = 0;
};

// The shortest transition under the constraints (time scaling tau = t / T).
MinTime solve_min_time(const PlanRequest& r, const Resolved& s, double d_star,
                       const IpoptSettings& settings, double smoothness, double guess) {
  PlanProblemSpec spec = base_spec(r, s, d_star);
  spec.objective = PlanObjectiveType::kMinTime;
  spec.smoothness = smoothness;
  const BsplineBasis basis = BsplineBasis::clamped(r.degree, r.knots, 1.0);
  spec.start = transition_start(basis, spec.log_ends->first, spec.log_ends->second);
  spec.start_extra = guess;
  const PlanProblem problem(basis, spec);
  MinTime result;
  result.outcome = solve_with_ipopt(problem, min_time_settings(settings));
  result.duration = result.outcome.x[problem.extra_index()];
  return result;
}

void fill_ranges(PlanSummary& summary, const BsplineLogReference& ref, const Resolved& s,
                 double d_min, double d_max) {
  const auto range = ref.exact_log_derivative_range();
  summary.inf_ratio = range->first, summary.sup_ratio = range->second;
  summary.margin = std::min(s.d_lo - d_min - summary.sup_ratio, d_max - s.d_hi + summary.inf_ratio);
}

}  // namespace

std::string objective_name(PlanObjectiveType type) {
  switch (type) {
    case PlanObjectiveType::kYield:
      return "yield";
    case PlanObjectiveType::kHarvest:
      return "harvest";
    case PlanObjectiveType::kDemand:
      return "demand";
    case PlanObjectiveType::kMargin:
      return "margin";
    case PlanObjectiveType::kMinTime:
      return "min_time";
  }
  return "unknown";
}

std::optional<double> steady_state_objective(const PlanRequest& r, double d_star, double d_min,
                                             double d_max) {
  const Resolved s = resolve(r, d_star, d_min, d_max);
  if (r.objective == PlanObjectiveType::kMinTime) return std::nullopt;
  if (r.objective == PlanObjectiveType::kMargin) return std::min(s.slope_hi0, -s.slope_lo0);
  const double T = r.horizon;
  const QuadratureRule rule = gauss_legendre_rule(0.0, T, r.knots, r.points_per_span);
  Eigen::VectorXd w(rule.nodes.size()), d(rule.nodes.size());
  for (int i = 0; i < rule.nodes.size(); ++i)
    w[i] = r.weight(rule.nodes[i]), d[i] = r.demand(rule.nodes[i]);
  if (r.objective == PlanObjectiveType::kDemand) {
    // min over y in [y_min, y_max] of int (D* y - d)^2: a clamped least-squares constant.
    const double y = std::clamp(rule.integrate(d) / (d_star * T), s.y_min, s.y_max);
    return rule.integrate((d_star * y - d.array()).square().matrix());
  }
  // yield: y mean(w); harvest: D* y mean(w) (v' = 0): the best bound wins.
  const double mean_w = rule.integrate(w) / T;
  const double y = mean_w >= 0 ? s.y_max : s.y_min;
  return (r.objective == PlanObjectiveType::kHarvest ? d_star : 1.0) * y * mean_w;
}

PlannedReference plan_reference(const PlanRequest& r, double d_star, double d_min, double d_max,
                                const PlanOptions& options) {
  validate(options);
  const Resolved s = resolve(r, d_star, d_min, d_max);
  const IpoptSettings settings = settings_from(options);
  PlannedReference planned;
  planned.dilution = d_star;
  PlanSummary& summary = planned.summary;
  summary.objective_name = objective_name(r.objective);
  summary.required_margin = s.margin;
  summary.objective_steady_state = steady_state_objective(r, d_star, d_min, d_max);

  const bool min_time = r.objective == PlanObjectiveType::kMinTime;
  if (s.transition && !min_time) {
    // The nearest feasible request: the shortest duration at this margin.
    IpoptSettings quiet = settings;
    quiet.derivative_test = "none", quiet.output_file.clear(), quiet.print_level = 0;
    const MinTime shortest = solve_min_time(r, s, d_star, quiet, 0.0, r.horizon);
    summary.seconds += shortest.outcome.seconds;
    if (shortest.outcome.converged) {
      summary.shortest_duration = shortest.duration;
      if (shortest.duration > r.horizon * (1 + 1e-9)) {
        summary.verdict = PlanSummary::Verdict::kInfeasibleRequest;
        summary.status = "Infeasible_Request";
        std::ostringstream m;
        m << "a transition " << format_number(r.from) << " -> " << format_number(r.to)
          << " with margin " << format_number(s.margin)
          << " needs duration >= " << format_number(shortest.duration) << " (horizon is "
          << format_number(r.horizon) << ", " << r.knots << " knot intervals, degree " << r.degree
          << ")";
        summary.message = m.str();
        return planned;
      }
    }
  }

  PlanProblemSpec spec = base_spec(r, s, d_star);
  BsplineBasis basis = min_time       ? BsplineBasis::clamped(r.degree, r.knots, 1.0)
                       : s.transition ? BsplineBasis::clamped(r.degree, r.knots, r.horizon)
                                      : BsplineBasis::periodic(r.degree, r.knots, r.horizon);
  if (s.transition) spec.start = transition_start(basis, std::log(r.from), std::log(r.to));
  if (r.objective == PlanObjectiveType::kMargin)
    spec.slope_lower = s.slope_lo0 + kSafety, spec.slope_upper = s.slope_hi0 - kSafety;
  spec.start_extra = r.horizon;
  const PlanProblem problem(basis, spec);
  const IpoptOutcome outcome =
      solve_with_ipopt(problem, min_time ? min_time_settings(settings) : settings);
  summary.status = outcome.status;
  summary.iterations = outcome.iterations;
  summary.seconds += outcome.seconds;
  if (!outcome.converged) {
    summary.verdict = PlanSummary::Verdict::kSolverFailure;
    summary.message = "Ipopt did not solve the " + summary.objective_name +
                      " plan: " + outcome.status + " after " + std::to_string(outcome.iterations) +
                      " iterations" + solver_failure_hint(outcome.status, settings);
    return planned;
  }
  const Eigen::VectorXd p = outcome.x.head(basis.num_parameters());
  BsplineBasis final_basis =
      min_time ? BsplineBasis::clamped(r.degree, r.knots, outcome.x[problem.extra_index()]) : basis;
  auto reference = std::make_shared<BsplineLogReference>(std::move(final_basis), p);
  summary.objective = problem.objective_value(outcome.x);
  fill_ranges(summary, *reference, s, d_min, d_max);
  if (min_time) summary.shortest_duration = summary.objective;
  const double slack = 1e-7;
  if (summary.margin < s.margin - slack ||
      (r.objective == PlanObjectiveType::kMargin && !(summary.margin > s.margin))) {
    summary.verdict = PlanSummary::Verdict::kInfeasibleRequest;
    summary.status = "Infeasible_Request";
    summary.message = "the planned reference has validity margin " + format_number(summary.margin) +
                      " < the required " + format_number(s.margin);
    return planned;
  }
  summary.ok = true;
  summary.verdict = PlanSummary::Verdict::kUsable;
  summary.message = "usable: v' certified in " +
                    interval_text(summary.inf_ratio, summary.sup_ratio) + " for every t >= 0";
  planned.reference = std::move(reference);
  return planned;
}

PlannedReference plan_reference(const PlanRequest& request, const AgeModel& model,
                                const PlanOptions& options) {
  const Equilibrium equilibrium = Equilibrium::compute(model);
  AssumptionSubject subject;  // A1, A2 and B1: what D* and the validity box rest on
  subject.equilibrium = &equilibrium;
  subject.dilution_min = model.dilution_min;
  subject.dilution_max = model.dilution_max;
  subject.b3 = false;
  require_standing_assumptions(check_standing_assumptions(subject));
  return plan_reference(request, equilibrium.dilution(), model.dilution_min, model.dilution_max,
                        options);
}

std::string PlanSummary::one_line() const {
  std::ostringstream o;
  o << objective_name << ": " << (ok ? "ok" : "NOT USABLE") << ", status " << status;
  if (ok) {
    o << ", objective " << format_number(objective);
    if (objective_steady_state)
      o << " (steady state " << format_number(*objective_steady_state) << ")";
    o << ", margin " << format_number(margin) << ", y'/y in "
      << interval_text(inf_ratio, sup_ratio);
  } else {
    o << ": " << message;
  }
  o << ", " << iterations << " iterations, " << format_number(std::round(seconds * 1e5) / 100)
    << " ms";
  return o.str();
}

std::string PlanSummary::full_report() const {
  std::ostringstream o;
  o << "Plan (" << objective_name << ")\n"
    << "  verdict:        " << (ok ? "usable" : "NOT USABLE") << "\n"
    << "  status:         " << status << " (" << iterations << " iterations, "
    << format_number(std::round(seconds * 1e5) / 100) << " ms)\n"
    << "  message:        " << message << "\n";
  if (ok) {
    o << "  objective:      " << format_number(objective) << "\n";
    if (objective_steady_state)
      o << "  steady state:   " << format_number(*objective_steady_state)
        << " (best constant operation under the same bounds)\n";
    o << "  y'/y range:     " << interval_text(inf_ratio, sup_ratio) << " (exact, all t >= 0)\n"
      << "  margin:         " << format_number(margin) << " (required "
      << format_number(required_margin) << ")\n";
  }
  if (shortest_duration)
    o << "  shortest duration at this margin: " << format_number(*shortest_duration) << "\n";
  return o.str();
}

}  // namespace yieldtrack
