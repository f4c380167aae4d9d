// design-experiment: the sampling times that make a fit most informative.
// For nominal constants theta0, an initial profile, a duration T, N samples
// and a noise level sigma, the Fisher information of sampling times t_1..t_N is
//   F = sum_i J_i^T J_i / sigma^2,   J_i = d g(t_i)/d theta            (relative noise)
//                                    J_i = yhat_i d g(t_i)/d theta     (absolute noise)
// with g = ln <p, u[t]> (identify/free_output_model.h) and its Richardson
// sensitivities (identify/sensitivity.h). The times maximise log det F
// (D-optimal: the smallest predicted confidence volume) over a grid of
// candidates on [0, T], at least `min_spacing` apart: a greedy choice, then
// exchanges of one time for another while log det F grows. The predicted
// covariance of the estimates is F^{-1} (their standard errors), compared with
// N equally spaced samples t_i = i T / (N - 1). Under relative noise the
// dilution schedule does not change F (D factors out); under absolute noise
// it scales yhat.
//
// Thread safety: design_experiment keeps no state; safe from any thread.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include <yieldtrack/identify/fit_spec.h>

namespace yieldtrack {

struct DesignSpec {
  ModelSpec model;              // its constants are the nominal values
  Constants profile_constants;  // nominal values of the names only the profile uses
  ProfileSpec initial_profile;
  // The names to estimate, with their nominal values (`initial`) and bounds
  // (the difference stencils stay inside them).
  std::vector<EstimatedConstant> estimate;
  double duration = 0;  // T
  int samples = 0;      // N
  NoiseModel noise = NoiseModel::kRelative;
  double noise_level = 0.01;  // sigma: of ln y (relative) or of y (absolute)
  // The dilution: a schedule (t from 0, zero-order hold) or, when empty, the
  // constant `dilution` (NaN: the nominal D*).
  ReactorLog schedule;
  double dilution = NAN;
  double min_spacing = 0;  // 0: T / (2 N)
  // Equally spaced candidates on [0, T]; 0: the multiples of a round step
  // (1, 2, 2.5 or 5 times a power of ten) of at most T / (40 N), and T.
  int candidates = 0;
  CharacteristicsOptions plant;
};

struct DesignResult {
  std::vector<std::string> parameters;
  Eigen::VectorXd nominal;
  std::vector<double> times, equal_times;                  // D-optimal, equally spaced
  Eigen::VectorXd standard_errors, equal_standard_errors;  // predicted, sqrt(diag F^{-1})
  Eigen::MatrixXd covariance, equal_covariance;            // F^{-1}
  double log_det = 0, equal_log_det = 0;                   // log det F
  double equilibrium_dilution = 0;                         // nominal D*
  int exchanges = 0;  // accepted exchanges after the greedy choice
  // The plan in fit's CSV format: rows at t = 0, the sampling times and the
  // schedule's changes; y empty; `measure` marks the sampling rows.
  ReactorLog plan;
  std::vector<bool> measure;
};

// InputError for a bad spec (names, bounds, duration, samples, spacing that
// cannot fit N samples, noise level, a schedule outside the dilution bounds)
// and when F is singular (a name the output does not depend on).
DesignResult design_experiment(const DesignSpec& spec);

}  // namespace yieldtrack
