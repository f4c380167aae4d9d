// A smooth nonlinear program in the form Ipopt solves:
//   minimise f(x)  subject to  x_l <= x <= x_u,  g_l <= g(x) <= g_u,
// with the exact gradient, the constraint Jacobian in a fixed sparsity
// pattern, and the Hessian of the Lagrangian sigma f + sum_i lambda_i g_i in
// a fixed lower-triangular pattern. Plain code: the Ipopt adapter
// (planner/ipopt_adapter.h) only copies arrays in and out.
//
// Thread safety: the members are const and implementations keep no mutable state, so a problem may
// be evaluated from many threads at once; PlanProblem does.
#pragma once

#include <Eigen/Dense>
#include <utility>
#include <vector>

namespace yieldtrack {

using SparsityPattern = std::vector<std::pair<int, int>>;  // (row, column) pairs

class NlpProblem {
 public:
  virtual ~NlpProblem() = default;

  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  virtual Eigen::VectorXd variable_lower() const = 0;
  virtual Eigen::VectorXd variable_upper() const = 0;
  virtual Eigen::VectorXd constraint_lower() const = 0;
  virtual Eigen::VectorXd constraint_upper() const = 0;
  virtual Eigen::VectorXd starting_point() const = 0;

  virtual double objective(const Eigen::VectorXd& x) const = 0;
  virtual Eigen::VectorXd gradient(const Eigen::VectorXd& x) const = 0;
  virtual Eigen::VectorXd constraints(const Eigen::VectorXd& x) const = 0;
  virtual const SparsityPattern& jacobian_pattern() const = 0;
  virtual Eigen::VectorXd jacobian_values(const Eigen::VectorXd& x) const = 0;
  // Lower triangle (row >= column) of sigma * f'' + sum_i lambda_i g_i''.
  virtual const SparsityPattern& hessian_pattern() const = 0;
  virtual Eigen::VectorXd hessian_values(const Eigen::VectorXd& x, double sigma,
                                         const Eigen::VectorXd& lambda) const = 0;
};

}  // namespace yieldtrack
