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

bool at_bound(double d, const DilutionBounds& bounds) {
  double tol = 1e-12 * (1 + std::abs(bounds.max));
  return d <= bounds.min + tol || d >= bounds.max - tol;
}

// E_i = max_{j >= i} |e_j|.
std::vector<double> envelope_of(const std::vector<double>& e) {
  std::vector<double> envelope(e.size());
  double running = 0;
  for (std::size_t i = e.size(); i-- > 0;) {
    running = std::max(running, std::abs(e[i]));
    envelope[i] = running;
  }
  return envelope;
}

// The numerical noise of |e| at the end of the run: rounding and solver noise are
// rough from sample to sample while the error's modes are smooth on the output
// grid, so the largest second difference over the last tenth of the run bounds it.
double noise_level(const std::vector<double>& e) {
  double worst = 0;
  std::size_t n = e.size(), from = n - std::max<std::size_t>(3, n / 10);
  for (std::size_t i = std::max<std::size_t>(from, 1); i + 1 < n; ++i) {
    worst = std::max(worst, std::abs(e[i - 1] - 2 * e[i] + e[i + 1]));
  }
  return worst;
}

double cross(const std::vector<double>& t, const std::vector<double>& l, std::size_t a,
             std::size_t b, std::size_t c) {
  return (t[b] - t[a]) * (l[c] - l[a]) - (l[b] - l[a]) * (t[c] - t[a]);
}

// The upper hull of (t_i, ln|e_i|) over `points` (indices in increasing t).
std::vector<std::size_t> upper_hull(const std::vector<double>& t, const std::vector<double>& l,
                                    const std::vector<std::size_t>& points) {
  std::vector<std::size_t> hull;
  for (std::size_t i : points) {
    while (hull.size() >= 2 && cross(t, l, hull[hull.size() - 2], hull.back(), i) >= 0) {
      hull.pop_back();
    }
    hull.push_back(i);
  }
  return hull;
}

// The envelope's slope: the median, weighted by length in t, of the slopes of
// the hull's edges. For an oscillating error the long edges join the tops of
// successive lobes (slope -r); the short ones follow the flanks of the lobes cut
// by the window's ends and carry little weight.
std::optional<double> envelope_slope(const std::vector<double>& t, const std::vector<double>& l,
                                     const std::vector<std::size_t>& hull) {
  std::vector<std::pair<double, double>> edges;  // (slope, length)
  double total = 0;
  for (std::size_t k = 1; k < hull.size(); ++k) {
    double length = t[hull[k]] - t[hull[k - 1]];
    edges.emplace_back((l[hull[k]] - l[hull[k - 1]]) / length, length);
    total += length;
  }
  if (edges.empty() || !(total > 0)) return std::nullopt;
  std::sort(edges.begin(), edges.end());
  double covered = 0;
  for (auto [slope, length] : edges) {
    covered += length;
    if (covered >= 0.5 * total) return slope;
  }
  return edges.back().first;
}

void fit_decay(const ClosedLoopResult& run, const MetricsOptions& o, TrackingMetrics& m) {
  const std::vector<double>& t = run.t;
  if (t.size() < 5) return;
  double floor = std::max(o.noise_floor, o.noise_factor * noise_level(run.log_error));
  std::vector<double> envelope = envelope_of(run.log_error);
  std::size_t last = t.size();
  for (std::size_t i = t.size(); i-- > 0;) {
    if (envelope[i] > floor) {
      last = i;
      break;
    }
  }
  if (last == t.size()) return;  // never above the noise floor
  std::size_t free = std::lower_bound(t.begin(), t.end(), m.last_saturated) - t.begin();
  if (free >= last) return;
  double t_a = t[free] + (1.0 - o.tail_fraction) * (t[last] - t[free]);
  std::size_t first = std::lower_bound(t.begin(), t.end(), t_a) - t.begin();
  std::vector<double> l(t.size());
  std::vector<std::size_t> above;
  for (std::size_t i = 0; i < t.size(); ++i) {
    double v = std::abs(run.log_error[i]);
    l[i] = v > 0 ? std::log(v) : -HUGE_VAL;
    if (i >= first && i <= last && v > floor) above.push_back(i);
  }
  std::vector<std::size_t> hull = upper_hull(t, l, above);
  m.decay_fit_points = static_cast<int>(hull.size());
  m.decay_fit_start = t[first];
  m.decay_fit_end = t[last];
  bool signal = std::log10(envelope[first] / envelope[last]) >= o.min_decades;
  if (!signal || static_cast<int>(above.size()) < o.min_fit_points) return;
  auto slope = envelope_slope(t, l, hull);
  if (slope) m.decay_rate = -*slope;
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
  fit_decay(run, options, m);
  return m;
}

}  // namespace yieldtrack
