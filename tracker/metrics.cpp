#include <algorithm>
#include <cmath>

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

void fit_decay(const ClosedLoopResult& run, const MetricsOptions& o, double t_start,
               TrackingMetrics& m) {
  m.decay_rate.reset();
  m.decay_fit_points = 0;
  if (run.t.size() < 3) return;
  double n = 0, st = 0, sl = 0, stt = 0, stl = 0;
  bool started = false;
  for (std::size_t i = 0; i < run.t.size(); ++i) {
    double e = std::abs(run.log_error[i]);
    if (run.t[i] < t_start || !(e > o.noise_floor)) continue;
    if (!started) m.decay_fit_start = run.t[i];
    started = true;
    m.decay_fit_end = run.t[i];
    double l = std::log(e);
    n += 1;
    st += run.t[i];
    sl += l;
    stt += run.t[i] * run.t[i];
    stl += run.t[i] * l;
  }
  m.decay_fit_points = static_cast<int>(n);
  double denominator = n * stt - st * st;
  if (n < 3 || !(denominator > 0)) return;
  m.decay_rate = -(n * stl - st * sl) / denominator;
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
    double d = run.dilution[i - 1];
    double tol = 1e-12 * (1 + std::abs(bounds.max));
    if (d <= bounds.min + tol || d >= bounds.max - tol) saturated += dt;
  }
  double span = run.t.empty() ? 0 : run.t.back() - run.t.front();
  m.saturation_fraction = span > 0 ? saturated / span : 0;
  m.settling_time = settling_time(run, options.settling_band);
  double t_tail = run.t.empty() ? 0 : run.t.back() * (1.0 - options.tail_fraction);
  fit_decay(run, options, t_tail, m);
  if (m.decay_fit_points < options.min_fit_points) {
    fit_decay(run, options, m.settling_time.value_or(0.0), m);
  }
  return m;
}

}  // namespace yieldtrack
