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
//
// Thread safety: Equilibrium is immutable after construction; one instance may be shared by any
// number of threads.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <optional>

#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/quadrature.h>

namespace yieldtrack {

struct EquilibriumOptions {
  int panels = 16;           // Gauss-Legendre panels on [0, A]
  int points = 20;           // nodes per panel
  double tolerance = 1e-13;  // relative tolerance on D*
};

class Equilibrium {
 public:
  // Throws InputError if D* does not exist (A1 fails: k = 0), NumericalError on non-convergence.
  static Equilibrium compute(const AgeModel& model, const EquilibriumOptions& options = {});

  const AgeModel& model() const { return model_; }
  double dilution() const { return dilution_; }  // D*, (LotkaSharpe)

  double cumulative_mortality(double a) const;  // int_0^a mu
  double survival(double a) const;              // S(a) = exp(-D* a - int_0^a mu)
  double normalised_kernel(double a) const;     // k~(a)
  double kernel_tail(double a) const;           // int_a^A k~(s) ds
  double mean_age() const;                      // int_0^A a k~(a) da  (= <pi, x*> <p, S>)
  double profile(double a) const;               // x*(a), (x*(a))
  // x* on [from, to] (0 <= from <= to) by interval arithmetic: with mu in
  // [m_lo, m_hi] on [0, to] (its enclosure), int_0^a mu lies in a [m_lo, m_hi],
  // so x*(a) = S(a)/<p, S> lies in exp(-(D* + [m_lo, m_hi]) [from, to]) / <p, S>
  // (<p, S> the computed normaliser). nullopt if mu has no enclosure.
  std::optional<Interval> profile_enclosure(double from, double to) const;
  double output_kernel(double a) const;                             // g(a) = x*(a) p(a), (g(a))
  double adjoint(double a) const;                                   // pi(a), (pi_0)
  double projection(const std::function<double(double)>& f) const;  // Pi(f), (def_Pi)

  // The age quadrature used throughout, and the derived functions at its nodes.
  const QuadratureRule& rule() const { return rule_; }
  const Eigen::VectorXd& kernel_at_nodes() const { return kernel_nodes_; }      // k~
  const Eigen::VectorXd& profile_at_nodes() const { return profile_nodes_; }    // x*
  const Eigen::VectorXd& output_kernel_at_nodes() const { return g_nodes_; }    // g
  const Eigen::VectorXd& adjoint_at_nodes() const { return adjoint_nodes_; }    // pi
  const Eigen::VectorXd& kernel_tail_at_nodes() const { return tail_nodes_; }   // int_a^A k~
  const Eigen::VectorXd& survival_at_nodes() const { return survival_nodes_; }  // S
  const Eigen::VectorXd& cumulative_mortality_at_nodes() const {
    return mortality_cumulative_nodes_;
  }
  double output_normaliser() const { return output_normaliser_; }  // <p, S>

 private:
  AgeModel model_;
  double dilution_ = 0;
  double output_normaliser_ = 1;  // <p, S>
  double mean_age_ = 0;
  QuadratureRule rule_;
  Eigen::VectorXd mortality_cumulative_nodes_, kernel_nodes_, profile_nodes_, g_nodes_,
      adjoint_nodes_;
  Eigen::VectorXd tail_nodes_, survival_nodes_;
  std::vector<double> mortality_before_edge_;  // int_0^{edge_j} mu
  std::vector<double> tail_after_edge_;        // int_{edge_{j+1}}^A k~
  double pi_xstar_ = 1;                        // <pi, x*>
};

// int_0^A k(a) exp(-D a - int_0^a mu) da on the equilibrium's quadrature (LotkaSharpe).
double lotka_sharpe_integral(const AgeModel& model, double dilution,
                             const EquilibriumOptions& options = {});

// D* for a model, without the rest (used by calibration and robust planning).
double equilibrium_dilution(const AgeModel& model, const EquilibriumOptions& options = {});

}  // namespace yieldtrack
