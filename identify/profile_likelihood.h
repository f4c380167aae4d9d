// The profile likelihood of one estimate (identify/fit.h):
//   Delta_j(v) = (min_{theta_j = v} sum r^2 - S_min) / s^2,
// walked from the estimate towards each bound: the first step is
// t_{0.975} SE_j (a tenth of the way to the bound when the SE is unknown),
// the next ones predicted by sqrt(Delta) growing linearly (exact for a
// quadratic profile), at most 4 times the distance so far. When Delta passes
// the threshold, the crossing is refined in sqrt(Delta) (regula falsi) until
// Delta is within 2 % of the threshold; when the bound is reached below it,
// that side has no end (not identifiable from these data). Each point refits
// the other estimates from the previous point's values.
//
// Thread safety: a function of its arguments; safe from any thread.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "identify/least_squares.h"
#include <yieldtrack/identify/fit.h>

namespace yieldtrack::identify_detail {

struct ProfileRequest {
  int parameter = 0;
  Eigen::VectorXd estimate;   // theta-hat
  double minimum = 0;         // S_min = sum r^2 at theta-hat
  double variance = 0;        // s^2
  double threshold = 0;       // t_{0.975, n-p}^2
  double standard_error = 0;  // SE_j (NaN: unknown)
};

struct ProfileSide {
  std::optional<double> end;      // none: below the threshold up to the bound
  bool stopped_unusable = false;  // the model could not be evaluated further out
  std::vector<ProfilePoint> points;
  double lowest_delta = 0;  // < 0: a lower sum of squares was found
  Eigen::VectorXd lowest_theta;
};

// direction +1: towards the upper bound, -1: towards the lower one.
ProfileSide profile_side(const LeastSquaresProblem& problem, const ProfileRequest& request,
                         double direction);

}  // namespace yieldtrack::identify_detail
