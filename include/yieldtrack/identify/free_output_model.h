// The D-independent part of a reactor's output, as a function of the
// estimated constants theta (identify/fit_spec.h):
//   y(t) = exp(-int_{t_0}^t D) <p, u[tau]>,   tau = t - t_0,
// with u the D = 0 solution from the experiment's initial profile x0 (D
// factors out, tracker/plant.h). So
//   g(tau; theta) = ln <p, u[tau]> = ln h(tau) + D* tau,   h = e^{-D* tau} <p, u[tau]>,
// is computed once per parameter value by the exact plant
// (tracker/characteristics_plant.h) and serves every experiment's dilution
// record. The model is rebuilt from its spec with the estimated constants
// (build_model, which also calibrates); a profile-only name changes only the
// profiles that use it.
//
// Thread safety: immutable after construction; its const members may be
// called from many threads at once.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include <yieldtrack/identify/fit_spec.h>
#include <yieldtrack/model/equilibrium.h>

namespace yieldtrack {

class FreeOutputModel {
 public:
  // `times[e]`: the times tau >= 0 (from the log's first row) at which
  // experiment e's g is wanted; `horizon[e]` the plant's horizon (at least
  // the largest of them). The spec must be valid (validate_fit_spec).
  FreeOutputModel(FitSpec spec, std::vector<std::vector<double>> times,
                  std::vector<double> horizon);

  int parameters() const { return static_cast<int>(spec_.estimate.size()); }
  int experiments() const { return static_cast<int>(times_.size()); }
  const std::vector<double>& times(int experiment) const { return times_[experiment]; }
  const FitSpec& spec() const { return spec_; }
  // True when parameter j is a constant of the model (it moves D*), false
  // for a profile-only name.
  bool is_model_constant(int j) const { return model_constant_[j]; }
  // Whether parameter j can change experiment e's output.
  bool affects(int j, int experiment) const;

  // The model at theta (its constants, calibration done) and its equilibrium.
  // InputError or NumericalError when the model cannot be built or has no D*.
  std::shared_ptr<const Equilibrium> equilibrium(const Eigen::VectorXd& theta) const;
  // The initial profile of experiment e at theta on that equilibrium.
  AgeFunction initial_profile(const Equilibrium& equilibrium, const Eigen::VectorXd& theta,
                              int experiment) const;
  // g(tau) at the experiment's times. NumericalError when <p, u[tau]> is not
  // positive and finite (no logarithm).
  Eigen::VectorXd log_output(const Equilibrium& equilibrium, const Eigen::VectorXd& theta,
                             int experiment) const;

  struct Prediction {
    double dilution = 0;                      // D* at theta
    std::vector<Eigen::VectorXd> log_output;  // g per experiment
  };
  Prediction evaluate(const Eigen::VectorXd& theta) const;

  // The model's constants at theta (with the calibration done) and the
  // values of the profile-only names.
  Constants model_constants(const Eigen::VectorXd& theta) const;
  Constants profile_constants(const Eigen::VectorXd& theta) const;

 private:
  FitSpec spec_;
  std::vector<std::vector<double>> times_;
  std::vector<double> horizon_;
  std::vector<bool> model_constant_;
  std::vector<std::vector<bool>> affects_;  // [parameter][experiment]
};

}  // namespace yieldtrack
