// Tracking metrics of a closed-loop run, from the series e(t) = ln(y/y_ref):
//   max |e| after chosen times, int_0^T e^2 dt (trapezoid on the output grid),
//   settling time to 1 % (first t after which |y/y_ref - 1| <= 0.01 stays),
//   the observed exponential decay rate of |e|, and the fraction of time the
//   dilution sits at a bound.
// The observed decay rate fits the envelope of |e| (the modes of the error loop
// may oscillate). The noise floor is the larger of `noise_floor` and
// `noise_factor` times the largest second difference of e over the last tenth
// of the run (rounding and solver noise are rough, the error's modes smooth).
// The window [t_a, t_b]: t_b is the last time the envelope max_{s >= t} |e(s)|
// is above the floor, t_a starts the last `tail_fraction` of the span since D
// last left a bound. The slope of ln|e| is the length-weighted median of the
// slopes of the edges of its upper hull on the window (the long edges join the
// tops of successive lobes). Null when the envelope falls by less than `min_decades` over the
// window or fewer than `min_fit_points` samples lie above the floor.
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
  double tail_fraction = 0.7;  // the fit window: this last part of the unsaturated span
  double noise_floor = 1e-14;  // |e| at or below this is never fitted
  double noise_factor = 10;    // the floor: this times the noise measured on the tail
  double min_decades = 1.0;    // the envelope must fall by this many decades over the window
  int min_fit_points = 10;     // samples above the floor needed for a rate
};

struct TrackingMetrics {
  std::vector<std::pair<double, double>> max_abs_log_error_after;  // (t0, max |e|)
  double integral_squared_log_error = 0;
  std::optional<double> settling_time;  // none if the run never settles
  std::optional<double> decay_rate;     // fitted r in |e| ~ C e^{-r t}; none without signal
  int decay_fit_points = 0;
  double decay_fit_start = 0, decay_fit_end = 0;
  double last_saturated = 0;       // end of the last interval with D at a bound (0: never)
  double saturation_fraction = 0;  // time at D_min or D_max / horizon
};

TrackingMetrics compute_metrics(const ClosedLoopResult& run, const DilutionBounds& bounds,
                                const MetricsOptions& options = {});

}  // namespace yieldtrack
