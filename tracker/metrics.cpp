#include <algorithm>
#include <cmath>

#include <yieldtrack/tracker/decay_fit.h>
#include <yieldtrack/tracker/metrics.h>

namespace yieldtrack {
namespace {

std::optional<double> settling_time(const ClosedLoopResult& run, double band) {
  std::optional<double> settled;
  for (std::size_t i = run.t.size(); i-- > 0;) {
    if (std::abs(run.y[i] / run.y_ref[i] - 1.0) > band) break;
    settled = run.t[i];
  }
  return settled;
}

bool at_bound(double d, const DilutionBounds& bounds) {
  double tol = 1e-12 * (1 + std::abs(bounds.max));
  return d <= bounds.min + tol || d >= bounds.max - tol;
}

void fit_decay_of_error(const ClosedLoopResult& run, const DecayFitOptions& o, TrackingMetrics& m) {
  DecayFit fit = fit_decay(run.t, run.log_error, m.last_saturated, o);
  m.decay_rate = fit.rate;
  m.decay_fit_points = fit.points;
  m.decay_fit_start = fit.start;
  m.decay_fit_end = fit.end;
}

}  // namespace

TrackingMetrics compute_metrics(const ClosedLoopResult& run, const DilutionBounds& bounds,
                                const MetricsOptions& options) {
  TrackingMetrics m;
  for (double t0 : options.max_after) {
    if (run.t.empty() || t0 > run.t.back()) continue;
    double worst = 0;
    for (std::size_t i = 0; i < run.t.size(); ++i) {
      if (run.t[i] >= t0) worst = std::max(worst, std::abs(run.log_error[i]));
    }
    m.max_abs_log_error_after.emplace_back(t0, worst);
  }
  double saturated = 0;
  for (std::size_t i = 1; i < run.t.size(); ++i) {
    double dt = run.t[i] - run.t[i - 1];
    double a = run.log_error[i - 1], b = run.log_error[i];
    m.integral_squared_log_error += 0.5 * dt * (a * a + b * b);
    if (at_bound(run.dilution[i - 1], bounds)) {
      saturated += dt;
      m.last_saturated = run.t[i];
    }
  }
  double span = run.t.empty() ? 0 : run.t.back() - run.t.front();
  m.saturation_fraction = span > 0 ? saturated / span : 0;
  m.settling_time = settling_time(run, options.settling_band);
  fit_decay_of_error(run, options.decay_fit, m);
  return m;
}

}  // namespace yieldtrack
