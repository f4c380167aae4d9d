#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <optional>
#include <vector>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/observer_certificate.h>

namespace yieldtrack {
namespace {

// The feasible set of the first inequality of (ineq_p12), parametrised by the
// unit box (u, v) in (0, 1) x (-1, 1):
//   p1 = (2 l1 / l2) u,  p2 = (2 + l1 p1 + r v) / (2 l2),  r = 2 sqrt(p1 (2 l1 - l2 p1)),
// so that 2 + l1 p1 - 2 l2 p2 = -r v and the inequality reads r^2 v^2 < r^2.
struct UnitBox {
  double l1, l2;
  Eigen::Vector2d parameters(double u, double v) const {
    double p1 = 2.0 * l1 / l2 * u;
    double r = 2.0 * std::sqrt(std::max(0.0, p1 * (2.0 * l1 - l2 * p1)));
    return {p1, (2.0 + l1 * p1 + r * v) / (2.0 * l2)};
  }
};

struct LocalProblem {
  UnitBox box;
  double margin;
  int evaluations = 0;
};

double objective(const std::vector<double>& x, std::vector<double>& gradient, void* data) {
  auto* problem = static_cast<LocalProblem*>(data);
  ++problem->evaluations;
  if (!gradient.empty()) throw NumericalError("observer optimisation: gradient requested");
  Eigen::Vector2d p = problem->box.parameters(x[0], x[1]);
  ObserverAnalysis a = analyse_observer(problem->box.l1, problem->box.l2, p[0], p[1]);
  return a.K1_tilde > 0 ? a.beta1 : a.K1_tilde;  // beta1, or a push back inside
}

// p1^2 - 4 p2 (1 - margin) <= 0: P positive definite, kept off its boundary.
double constraint(const std::vector<double>& x, std::vector<double>& gradient, void* data) {
  auto* problem = static_cast<LocalProblem*>(data);
  if (!gradient.empty()) throw NumericalError("observer optimisation: gradient requested");
  Eigen::Vector2d p = problem->box.parameters(x[0], x[1]);
  return p[0] * p[0] - 4.0 * p[1] * (1.0 - problem->margin);
}

struct Start {
  double u, v, beta1;
};

std::vector<Start> grid_starts(const UnitBox& box, const ObserverOptimisationOptions& options) {
  std::vector<Start> starts;
  for (int i = 0; i < options.grid; ++i) {
    for (int j = 0; j < options.grid; ++j) {
      double u = (i + 0.5) / options.grid;
      double v = -1.0 + (2.0 * j + 1.0) / options.grid;
      Eigen::Vector2d p = box.parameters(u, v);
      ObserverAnalysis a = analyse_observer(box.l1, box.l2, p[0], p[1]);
      if (a.feasible) starts.push_back({u, v, a.beta1});
    }
  }
  std::sort(starts.begin(), starts.end(),
            [](const Start& x, const Start& y) { return x.beta1 > y.beta1; });
  if (static_cast<int>(starts.size()) > options.starts) starts.resize(options.starts);
  return starts;
}

// The supergradient test of the point where P~ = p1 I (see the header): the
// U >= 0 with tr U = 1 and <U, dP~/dp_i> = 4 beta1 d lambda_max(P)/dp_i,
// dP~/dp1 = [[-l2, -l1/2], [-l1/2, 1]], dP~/dp2 = [[0, l2], [l2, 0]],
// dP/dp1 = [[0, -1/2], [-1/2, 0]], dP/dp2 = [[0, 0], [0, 1]].
// Returns the smallest eigenvalue of that U (>= 0: the point is optimal).
double scalar_point_condition(const ObserverAnalysis& a) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig;
  eig.computeDirect(a.P);
  const Eigen::Vector2d v = eig.eigenvectors().col(1);  // of K2
  const double g1 = -v[0] * v[1], g2 = v[1] * v[1], t4 = 4.0 * a.beta1;
  const double u12 = t4 * g2 / (2.0 * a.l2);
  const double u11 = (1.0 - a.l1 * u12 - t4 * g1) / (1.0 + a.l2), u22 = 1.0 - u11;
  const double half_trace = 0.5, gap = std::hypot(0.5 * (u11 - u22), u12);
  return half_trace - gap;
}

// beta1 at the point where P~ = p1 I, when that point is admissible (inside
// (ineq_p12) with the margin kept from p1^2 = 4 p2) and passes the test.
std::optional<ObserverAnalysis> scalar_point_optimum(double l1, double l2, double margin) {
  const double p1 = 2.0 * l1 / (1.0 + l2), p2 = (1.0 + 0.5 * l1 * p1) / l2;
  ObserverAnalysis a = analyse_observer(l1, l2, p1, p2);
  if (!a.feasible || p1 * p1 - 4.0 * p2 * (1.0 - margin) > 0) return std::nullopt;
  if (!(scalar_point_condition(a) >= 1e-12)) return std::nullopt;
  return a;
}

}  // namespace

Eigen::Matrix2d observer_matrix(double l1, double l2) {
  Eigen::Matrix2d L;
  L << -l1, 1.0, -l2, 0.0;
  return L;
}

Eigen::Vector2d observer_feasibility_margins(double l1, double l2, double p1, double p2) {
  double s = 2.0 + l1 * p1 - 2.0 * l2 * p2;
  return {8.0 * l1 * p1 - 4.0 * l2 * p1 * p1 - s * s, 4.0 * p2 - p1 * p1};
}

ObserverAnalysis analyse_observer(double l1, double l2, double p1, double p2) {
  ObserverAnalysis a;
  a.l1 = l1;
  a.l2 = l2;
  a.p1 = p1;
  a.p2 = p2;
  a.P << 1.0, -p1 / 2.0, -p1 / 2.0, p2;
  double off = l2 * p2 - l1 * p1 / 2.0 - 1.0;
  a.P_tilde << 2.0 * l1 - l2 * p1, off, off, p1;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig_p, eig_pt;
  eig_p.computeDirect(a.P, Eigen::EigenvaluesOnly);
  eig_pt.computeDirect(a.P_tilde, Eigen::EigenvaluesOnly);
  a.K1 = eig_p.eigenvalues()[0];
  a.K2 = eig_p.eigenvalues()[1];
  a.K1_tilde = eig_pt.eigenvalues()[0];
  Eigen::Vector2d margins = observer_feasibility_margins(l1, l2, p1, p2);
  a.feasible = p1 > 0 && margins[0] > 0 && margins[1] > 0;
  a.beta1 = a.K1_tilde / (4.0 * a.K2);
  double first = 2.0 * l1 - l2 * p1, second = l1 * p1 - 2.0 * l2 * p2;
  a.beta2 = (first * first + second * second) / (2.0 * a.K1_tilde);
  return a;
}

ObserverOptimum optimise_observer(double l1, double l2,
                                  const ObserverOptimisationOptions& options) {
  ObserverOptimum result;
  // For l1, l2 > 0 small p1 is always feasible; for l1 <= 0 or l2 <= 0 the
  // first inequality of (ineq_p12) cannot hold (it reduces to (s - 2)^2 < 0
  // or 8 l1 p1 - 4 l2 p1^2 <= 0), and L is not Hurwitz.
  if (!(l1 > 0) || !(l2 > 0) || !std::isfinite(l1) || !std::isfinite(l2)) {
    result.message = "(ineq_p12) has no solution (p1, p2) for l1 = " + format_number(l1) +
                     ", l2 = " + format_number(l2) + ": both observer gains must be positive";
    return result;
  }
  if (const auto optimum = options.scalar_point
                               ? scalar_point_optimum(l1, l2, options.boundary_margin)
                               : std::nullopt) {
    result.feasible = result.proven_optimal = true;
    result.best = *optimum;
    result.evaluations = 1;
    return result;
  }
  LocalProblem problem{UnitBox{l1, l2}, options.boundary_margin};
  std::vector<Start> starts = grid_starts(problem.box, options);
  if (starts.empty()) {
    result.message = "no (p1, p2) satisfying (ineq_p12) found on the search grid";
    return result;
  }
  double best_value = -1;
  Eigen::Vector2d best_p = Eigen::Vector2d::Zero();
  for (const Start& start : starts) {
    nlopt::opt opt(nlopt::LN_COBYLA, 2);
    opt.set_lower_bounds({1e-12, -1.0 + 1e-12});
    opt.set_upper_bounds({1.0 - 1e-12, 1.0 - 1e-12});
    opt.set_max_objective(objective, &problem);
    opt.add_inequality_constraint(constraint, &problem, 0.0);
    opt.set_xtol_rel(options.relative_tolerance);
    opt.set_ftol_rel(options.relative_tolerance);
    opt.set_maxeval(options.max_evaluations);
    opt.set_initial_step(0.5 / options.grid);
    std::vector<double> x = {start.u, start.v};
    double value = start.beta1;
    try {
      opt.optimize(x, value);
    } catch (const nlopt::roundoff_limited&) {
      // x holds the best point found; keep it
    }
    Eigen::Vector2d p = problem.box.parameters(x[0], x[1]);
    ObserverAnalysis a = analyse_observer(l1, l2, p[0], p[1]);
    if (a.feasible && a.beta1 > best_value) {
      best_value = a.beta1;
      best_p = p;
    }
  }
  result.evaluations = problem.evaluations;
  if (best_value <= 0) {
    result.message = "the optimiser found no feasible (p1, p2)";
    return result;
  }
  result.feasible = true;
  result.best = analyse_observer(l1, l2, best_p[0], best_p[1]);
  return result;
}

}  // namespace yieldtrack
