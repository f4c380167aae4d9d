// A planned yield reference whose logarithm is a B-spline (docs/planner.md):
//   v(t) = ln y_ref(t) = sum_i p_i b_i(t),   y_ref = e^v,   y_ref' = v' e^v,
// so the log-derivative y_ref'/y_ref of (ValidYref) is v' exactly.
// Beyond the domain [0, T]: a clamped spline is held constant (v' = 0 for
// t > T; "hold"), a periodic one repeats with period T ("repeat").
//
// Two bounds on v':
//   convex_hull_log_derivative_range()  min/max of the derivative coefficients
//       (what the planner constrains; valid for every t, possibly loose);
//   exact_log_derivative_range()        the exact inf/sup: v' is a polynomial
//       on each knot span, so its extrema are at span ends or at real roots of
//       v'' inside spans (found from v'' in power form, companion matrix).
//
// Thread safety: immutable after construction; safe to share between threads.
#pragma once

#include <utility>

#include <yieldtrack/model/bspline_basis.h>
#include <yieldtrack/model/reference.h>

namespace yieldtrack {

class BsplineLogReference : public YieldReference {
 public:
  // `parameters` are the basis parameters of v (size basis.num_parameters()).
  BsplineLogReference(BsplineBasis basis, Eigen::VectorXd parameters);

  const BsplineBasis& basis() const { return basis_; }
  const Eigen::VectorXd& parameters() const { return parameters_; }
  const Eigen::VectorXd& de_boor_coefficients() const {
    return coefficients_[0];
  }  // c = E p, size N

  double log_value(double t) const;                // v(t)
  double log_derivative(double t) const override;  // v'(t)
  double log_second_derivative(double t) const;    // v''(t)
  double value(double t) const override;           // e^v
  double derivative(double t) const override;      // v' e^v

  ReferenceTail tail() const override;
  std::vector<double> breakpoints() const override;  // interior knots
  std::optional<std::pair<double, double>> exact_log_derivative_range() const override;
  std::pair<double, double> convex_hull_log_derivative_range() const;
  // Not C1: degree 1 (v' jumps at the knots), or clamped with v'(T-) != 0
  // (v' jumps to 0 where the hold begins).
  std::string smoothness_defect() const override;
  std::string type() const override { return "bspline_log"; }

 private:
  double local_time(double t) const;  // t mapped into [0, T] (hold or repeat)
  bool beyond_hold(double t) const;   // clamped and t > T: v' = v'' = 0

  BsplineBasis basis_;
  Eigen::VectorXd parameters_;
  Eigen::VectorXd coefficients_[3];  // de Boor coefficients of v, v', v'' (those that exist)
};

}  // namespace yieldtrack
