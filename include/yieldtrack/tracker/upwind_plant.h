// The baseline a user would otherwise write: first-order upwind finite
// volumes in age for (PDE)-(BC), explicit in time.
//   cells i = 0..n-1 of width da = A/n, averages x_i (x0 sampled at the midpoints);
//   x_i <- [x_i - (dt/da)(x_i - x_{i-1})] exp(-dt (mu_i + D)),  dt <= cfl da,
//   x_{-1} = sum_i k_i x_i da  (BC),   y = sum_i p_i x_i da  (OE).
// With dt = da the transport is exact (a shift). D enters inside every step,
// so this plant is NOT a FactoredPlant: the closed loop advances it step by
// step together with the controller (tracker/closed_loop.h).
// Cost per step: two passes over the cells and one exp (exp(-dt mu_i) is kept
// for the last dt).
//
// Thread safety: not thread-safe: step() advances the state in place; one instance per thread
// (construction is safe from any thread).
#pragma once

#include <Eigen/Dense>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/age_model.h>

namespace yieldtrack {

struct UpwindOptions {
  int cells = 400;
  double cfl = 1.0;  // dt <= cfl * da, cfl in (0, 1]
};

class UpwindPlant {
 public:
  UpwindPlant(const AgeModel& model, const AgeFunction& x0, const UpwindOptions& options = {});

  double output() const;                  // y = <p, x>
  void step(double dt, double dilution);  // dt <= max_time_step()
  double max_time_step() const { return cfl_ * da_; }
  double time() const { return time_; }

  const Eigen::VectorXd& state() const { return x_; }    // cell averages
  const Eigen::VectorXd& ages() const { return ages_; }  // cell midpoints
  double cell_width() const { return da_; }

 private:
  double da_ = 0, cfl_ = 1, time_ = 0, decay_step_ = -1;
  Eigen::VectorXd ages_, x_, mortality_, birth_, weight_, next_;
  Eigen::VectorXd decay_;  // exp(-decay_step_ mu_i)
};

}  // namespace yieldtrack
