// fit: the constants of a model from reactor logs, with honest uncertainty.
//
// Data: for each measured row of each log, z_i = ln y_i + theta_i (relative
// noise; theta_i = int D, identify/reactor_log.h) or y_i (absolute noise).
// Model: g(tau_i; theta) = ln <p, u[tau_i]>, the exact plant's free output
// (identify/free_output_model.h): the dilution record factors out, so one
// plant per parameter value serves every experiment.
//   relative:  r_i = z_i - g_i          absolute:  r_i = y_i - exp(g_i - theta_i)
// Estimates: min 1/2 sum rho(r_i^2) within the bounds by Ceres
// (identify/least_squares.h), from the initial values and starts - 1 seeded
// points (a better minimum found from another start is returned, and the
// others are reported).
// Uncertainty, with n samples, p estimates and s^2 = sum r_i^2 / (n - p):
//   covariance  C = s^2 (J^T J)^+          (J by identify/sensitivity.h, Richardson)
//   interval_95 theta_j +- t_{0.975, n-p} sqrt(C_jj)
//   profile     Delta_j(v) = (min_{theta_j = v} sum r^2 - sum r^2) / s^2 <= t_{0.975, n-p}^2
//               (= F_{1, n-p}; for a model linear in theta both intervals agree);
//               a side whose profile stays below the threshold up to the bound has
//               no end: "not identifiable from these data".
// The band of the fitted output: g +- t_{0.975,n-p} sqrt(J(t) C J(t)^T) (delta method).
// What the data can tell is reported (notes, warnings): an age-independent
// part of mu acts like D and is identified only through D*; under relative
// noise the dilution record carries no information about the population;
// |correlation| > 0.99 names the combination the data fix.
//
// Thread safety: fit keeps no state; concurrent fits of different specs (or
// the same) on different threads are safe.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/identify/fit_spec.h>
#include <yieldtrack/model/age_model.h>

namespace yieldtrack {

struct ProfilePoint {
  double value = 0;  // theta_j held at this value
  double delta = 0;  // (sum r^2 - its minimum) / s^2, the others refitted
};

struct ParameterEstimate {
  std::string name;
  double value = 0;
  double standard_error = 0;                   // sqrt(C_jj); NaN when J does not determine it
  double interval_low = 0, interval_high = 0;  // interval_95 (NaN when the SE is)
  // profile_interval_95; an empty side: the profile stays below the
  // threshold up to that bound (not identifiable from these data).
  std::optional<double> profile_low, profile_high;
  bool profiled = false;              // the profile was computed (options.profiles)
  bool at_bound = false;              // the estimate sits on a bound
  bool model_constant = true;         // false: a name of the initial profiles
  std::vector<ProfilePoint> profile;  // sorted by value, the estimate included
};

struct SearchStart {
  Eigen::VectorXd initial, estimate;
  double cost = 0;         // 1/2 sum rho(r^2) at its end
  double residual_sd = 0;  // sqrt(sum r^2 / (n - p)) at its end
  int iterations = 0;
  bool converged = false, usable = false;
  std::string termination;
};

// One experiment's data and fit; residuals in the noise model's units
// (ln y for relative noise), NaN where nothing was measured.
struct ExperimentFit {
  std::string source;
  std::vector<double> t, dilution, y, fitted, residuals;  // per log row
  std::vector<bool> used;  // the row entered the fit (measured, within `samples`)
  // The fitted y on a fine grid with its 95 % confidence band.
  std::vector<double> curve_t, curve_y, curve_low, curve_high;
};

struct FitResult {
  std::vector<std::string> parameters;  // the estimated names, in spec order
  std::vector<ParameterEstimate> estimates;
  Eigen::MatrixXd covariance, correlation;  // NaN entries where undetermined
  int covariance_rank = 0;                  // rank of J (scaled): < parameters when deficient
  bool converged = false;
  int iterations = 0;      // of the search that gave the estimates
  int samples = 0;         // n, the measured rows used
  double residual_sd = 0;  // s
  double t_quantile = 0;   // t_{0.975, n - p}
  NoiseModel noise = NoiseModel::kRelative;
  double equilibrium_dilution = 0;     // D* of the fitted model
  double equilibrium_dilution_se = 0;  // by the delta method, sqrt(grad C grad^T)
  std::vector<std::string> warnings;   // correlations, bounds, local minima, rank
  std::vector<std::string> notes;      // what these data can and cannot tell
  std::vector<SearchStart> starts;     // every search, the user's initial values first
  int best_start = 0;
  Constants fitted_constants;   // the model's constants at the estimates (calibration done)
  Constants profile_constants;  // the profile-only names at the estimates
  AgeModel fitted_model;
  std::vector<ExperimentFit> experiments;
};

FitResult fit(const FitSpec& spec);

}  // namespace yieldtrack
