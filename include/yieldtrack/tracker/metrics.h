// Tracking metrics of a closed-loop run, from the series e(t) = ln(y/y_ref):
//   max |e| after chosen times, int_0^T e^2 dt (trapezoid on the output grid),
//   settling time to 1 % (first t after which |y/y_ref - 1| <= 0.01 stays),
//   the observed exponential decay rate of |e| (least squares of ln|e| vs t on
//   the tail, restricted to |e| above a noise floor), and the fraction of time
//   the dilution sits at a bound.
//
// Thread safety: pure functions of their arguments; safe to call from any thread.
#pragma once

#include <optional>
#include <vector>

#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/controller.h>

namespace yieldtrack {

struct MetricsOptions {
  std::vector<double> max_after = {0, 5, 10, 15};  // times t0 for max_{t >= t0} |e|
  double settling_band = 0.01;                     // relative band for the settling time
  double tail_fraction = 0.5;                      // fit the decay rate on the last part
  double noise_floor = 1e-12;  // |e| below this (round-off) is left out of the fit
  int min_fit_points = 10;     // fewer on the tail: fit on all points after settling
};

struct TrackingMetrics {
  std::vector<std::pair<double, double>> max_abs_log_error_after;  // (t0, max |e|)
  double integral_squared_log_error = 0;
  std::optional<double> settling_time;  // none if the run never settles
  std::optional<double> decay_rate;     // fitted r in |e| ~ C e^{-r t}; none if too few points
  int decay_fit_points = 0;
  double decay_fit_start = 0, decay_fit_end = 0;
  double saturation_fraction = 0;  // time at D_min or D_max / horizon
};

TrackingMetrics compute_metrics(const ClosedLoopResult& run, const DilutionBounds& bounds,
                                const MetricsOptions& options = {});

}  // namespace yieldtrack
