// The planning problem as a plain nonlinear program (docs/planner.md).
//
// Unknowns: the B-spline parameters p of v = ln y_ref (and the duration T for
// min_time, the margin m for the margin objective). With D1, D2 the
// derivative-coefficient maps of the basis (model/bspline_basis.h), the
// convex-hull property turns every constraint into a linear one that holds
// for all t:
//   validity   lo <= D1 p <= hi,  lo = D*_hi - D_max + margin,
//                                  hi = D*_lo - D_min - margin       (ValidYref)
//   capacity   ln y_min <= p_i <= ln y_max
//   slew       -r <= D2 p <= r                       (optional, |v''| <= r)
//   clamped    p_0 = p_1 = p_2 = ln(from), p_{N-3} = p_{N-2} = p_{N-1} = ln(to)
//              (v' = v'' = 0 at both ends; constant afterwards: C2)
// Objectives (minimised; s = smoothness weight, S = int B2^T B2 dt):
//   yield      -(1/T) int w y_ref dt                 + s p^T S p
//   harvest    -(1/T) int w (D* - v') y_ref dt       + s p^T S p
//   demand     int ((D* - v') e^v - d)^2 dt          + s p^T S p
//   margin     -m, with lo0 + m <= D1 p <= hi0 - m   + s p^T S p
//   min_time   T + s T^-3 p^T S_tau p, on tau = t/T in [0, 1]:
//              lo T <= D1_tau p <= hi T,  |D2_tau p| <= r T^2
// Integrals: Gauss-Legendre on each knot span (exact for the polynomial
// smoothness term; `points_per_span` nodes for the exponential terms).
//
// Thread safety: PlanProblem is immutable after construction; safe to share between threads.
#pragma once

#include <optional>
#include <utility>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/bspline_basis.h>
#include <yieldtrack/planner/nlp_problem.h>

namespace yieldtrack {

struct QuadratureRule;

enum class PlanObjectiveType { kYield, kHarvest, kDemand, kMargin, kMinTime };

struct PlanProblemSpec {
  PlanObjectiveType objective = PlanObjectiveType::kMargin;
  double dilution = 1.0;                              // nominal D* (in the harvest rate)
  double slope_lower = -0.5;                          // lo (or lo0 for the margin objective)
  double slope_upper = 0.5;                           // hi (or hi0)
  std::optional<double> slew;                         // r
  double log_lower = -10, log_upper = 10;             // ln y_min, ln y_max
  std::optional<std::pair<double, double>> log_ends;  // clamped: (v(0), v(T))
  double smoothness = 0.0;                            // s
  AgeFunction weight = AgeFunction::constant(1.0);    // w(t)
  AgeFunction demand;                                 // d(t)
  int points_per_span = 10;
  Eigen::VectorXd start;     // starting parameters
  double start_extra = 0.0;  // starting T (min_time) or m (margin)
};

class PlanProblem : public NlpProblem {
 public:
  // `basis` is on [0, T] (or [0, 1] for min_time, T then being a variable).
  PlanProblem(BsplineBasis basis, PlanProblemSpec spec);

  const BsplineBasis& basis() const { return basis_; }
  bool has_extra_variable() const { return extra_ >= 0; }
  int extra_index() const { return extra_; }  // T or m, -1 if none
  // The objective's own value (without smoothness, with the reward's sign
  // restored): mean yield, mean harvest, demand misfit, margin or duration.
  double objective_value(const Eigen::VectorXd& x) const;

  int num_variables() const override { return n_; }
  int num_constraints() const override { return static_cast<int>(row_lower_.size()); }
  Eigen::VectorXd variable_lower() const override { return x_lower_; }
  Eigen::VectorXd variable_upper() const override { return x_upper_; }
  Eigen::VectorXd constraint_lower() const override { return row_lower_; }
  Eigen::VectorXd constraint_upper() const override { return row_upper_; }
  Eigen::VectorXd starting_point() const override { return start_; }
  double objective(const Eigen::VectorXd& x) const override;
  Eigen::VectorXd gradient(const Eigen::VectorXd& x) const override;
  Eigen::VectorXd constraints(const Eigen::VectorXd& x) const override;
  const SparsityPattern& jacobian_pattern() const override { return jacobian_pattern_; }
  Eigen::VectorXd jacobian_values(const Eigen::VectorXd& x) const override;
  const SparsityPattern& hessian_pattern() const override { return hessian_pattern_; }
  Eigen::VectorXd hessian_values(const Eigen::VectorXd& x, double sigma,
                                 const Eigen::VectorXd& lambda) const override;
  // The full symmetric Hessian of sigma f + lambda^T g (tests, and hessian_values).
  Eigen::MatrixXd lagrangian_hessian(const Eigen::VectorXd& x, double sigma,
                                     const Eigen::VectorXd& lambda) const;

 private:
  struct Integrals;  // integrand sums at the nodes
  void set_up_quadrature();
  void set_up_integrands(const QuadratureRule& rule);
  void set_up_bounds();
  void add_rows(const Eigen::SparseMatrix<double>& map, double extra_coefficient, double lower,
                double upper, double quadratic = 0.0);
  Integrals integrate(const Eigen::VectorXd& p, int order) const;  // order 0, 1, 2
  Eigen::VectorXd parameters(const Eigen::VectorXd& x) const { return x.head(p_); }

  BsplineBasis basis_;
  PlanProblemSpec spec_;
  int p_ = 0, n_ = 0, extra_ = -1;
  Eigen::VectorXd x_lower_, x_upper_, start_;
  // Quadrature: weights and the basis (and derivatives) at the nodes.
  Eigen::VectorXd node_weights_, weight_at_nodes_, demand_at_nodes_;
  Eigen::MatrixXd b0_, b1_, smoothing_;  // Q x P, Q x P, P x P (int B2^T B2)
  // Constraints g = A x + a T^2 (a only on min_time slew rows).
  std::vector<Eigen::Triplet<double>> entries_;
  std::vector<std::pair<int, double>> quadratic_rows_;
  Eigen::VectorXd row_lower_, row_upper_;
  SparsityPattern jacobian_pattern_, hessian_pattern_;
};

}  // namespace yieldtrack
