// Tracking metrics of a closed-loop run, from the series e(t) = ln(y/y_ref):
//   max |e| after chosen times, int_0^T e^2 dt (trapezoid on the output grid),
//   settling time to 1 % (first t after which |y/y_ref - 1| <= 0.01 stays),
//   the observed exponential decay rate of |e|, and the fraction of time the
//   dilution sits at a bound.
// The observed decay rate fits the envelope of |e| above the run's noise floor,
// on the part of the run after D last left a bound (tracker/decay_fit.h).
//
// Thread safety: pure functions of their arguments; safe to call from any thread.
#pragma once

#include <optional>
#include <vector>

#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/controller.h>
#include <yieldtrack/tracker/decay_fit.h>

namespace yieldtrack {

struct MetricsOptions {
  std::vector<double> max_after = {0, 5, 10, 15};  // times t0 for max_{t >= t0} |e|
  double settling_band = 0.01;                     // relative band for the settling time
  DecayFitOptions decay_fit;  // the observed rate of |e|, fitted after the last saturation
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
