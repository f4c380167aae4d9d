// The equilibrium of the chemostat and the objects derived from it:
//   D*      root of 1 = int_0^A k(a) exp(-D a - int_0^a mu) da   (LotkaSharpe)
//   S(a)    exp(-D* a - int_0^a mu)        survival at D*
//   k~(a)   k(a) S(a)                      a probability density on [0, A]
//   x*(a)   S(a) / <p, S>                  so that <p, x*> = 1     (x*(a))
//   g(a)    x*(a) p(a)                                             (g(a))
//   pi(a)   int_a^A k(s) exp(D*(a-s) + int_s^a mu) ds = int_a^A k~ / S(a)   (pi_0)
//   Pi(f)   <pi, f> / <pi, x*>                                     (def_Pi)
// D* is found by bracketing then safeguarded Newton (the integral is strictly
// decreasing in D), to relative accuracy 1e-12.
#pragma once

#include <functional>

#include <Eigen/Dense>

#include "model/age_model.h"
#include "model/quadrature.h"

namespace yieldtrack {

struct EquilibriumOptions {
  int panels = 16;            // Gauss-Legendre panels on [0, A]
  int points = 20;            // nodes per panel
  double tolerance = 1e-13;   // relative tolerance on D*
};

class Equilibrium {
 public:
  // Throws InputError if D* does not exist (A1 fails: k = 0), NumericalError on non-convergence.
  static Equilibrium compute(const AgeModel& model, const EquilibriumOptions& options = {});

  const AgeModel& model() const { return model_; }
  double dilution() const { return dilution_; }  // D*, (LotkaSharpe)

  double cumulative_mortality(double a) const;   // int_0^a mu
  double survival(double a) const;              // S(a) = exp(-D* a - int_0^a mu)
  double normalised_kernel(double a) const;     // k~(a)
  double kernel_tail(double a) const;           // int_a^A k~(s) ds
  double mean_age() const;                      // int_0^A a k~(a) da  (= <pi, x*> <p, S>)
  double profile(double a) const;               // x*(a), (x*(a))
  double output_kernel(double a) const;         // g(a) = x*(a) p(a), (g(a))
  double adjoint(double a) const;               // pi(a), (pi_0)
  double projection(const std::function<double(double)>& f) const;  // Pi(f), (def_Pi)

  // The age quadrature used throughout, and the derived functions at its nodes.
  const QuadratureRule& rule() const { return rule_; }
  const Eigen::VectorXd& kernel_at_nodes() const { return kernel_nodes_; }   // k~
  const Eigen::VectorXd& profile_at_nodes() const { return profile_nodes_; } // x*
  const Eigen::VectorXd& output_kernel_at_nodes() const { return g_nodes_; } // g
  const Eigen::VectorXd& adjoint_at_nodes() const { return adjoint_nodes_; } // pi

 private:
  AgeModel model_;
  double dilution_ = 0;
  double output_normaliser_ = 1;  // <p, S>
  double mean_age_ = 0;
  QuadratureRule rule_;
  Eigen::VectorXd mortality_cumulative_nodes_, kernel_nodes_, profile_nodes_, g_nodes_,
      adjoint_nodes_;
};

// D* for a model, without the rest (used by calibration and robust planning).
double equilibrium_dilution(const AgeModel& model, const EquilibriumOptions& options = {});

}  // namespace yieldtrack
