#include <cmath>

#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/production.h>

namespace yieldtrack {
namespace {

// Signed distance outside the band (> 0 outside). A plan may touch its bounds,
// and the exact plant at its default tolerance is accurate to about 1e-9
// relative, so an excursion below kAccuracy of the bound is not a violation.
constexpr double kAccuracy = 1e-6;
double excess(double y, std::optional<double> lo, std::optional<double> hi) {
  double e = -1e300;
  if (lo) e = std::max(e, *lo * (1 - kAccuracy) - y);
  if (hi) e = std::max(e, y - *hi * (1 + kAccuracy));
  return e;
}

double crossing(double t0, double e0, double t1, double e1) {
  return t0 + (t1 - t0) * e0 / (e0 - e1);
}

}  // namespace

std::vector<std::pair<double, double>> capacity_violations(const std::vector<double>& t,
                                                           const std::vector<double>& y,
                                                           std::optional<double> y_min,
                                                           std::optional<double> y_max) {
  std::vector<std::pair<double, double>> out;
  if (t.empty() || (!y_min && !y_max)) return out;
  double start = 0;
  bool outside = excess(y[0], y_min, y_max) > 0;
  if (outside) start = t[0];
  for (std::size_t i = 1; i < t.size(); ++i) {
    double e0 = excess(y[i - 1], y_min, y_max), e1 = excess(y[i], y_min, y_max);
    if (!outside && e1 > 0) {
      start = crossing(t[i - 1], e0, t[i], e1);
      outside = true;
    } else if (outside && e1 <= 0) {
      out.emplace_back(start, crossing(t[i - 1], e0, t[i], e1));
      outside = false;
    }
  }
  if (outside) out.emplace_back(start, t.back());
  return out;
}

ProductionReport production_report(const ClosedLoopResult& run, const ProductionOptions& options) {
  ProductionReport p;
  p.harvest = run.harvest;
  p.revenue = run.revenue;
  p.demand_misfit = run.demand_misfit;
  if (options.y_min || options.y_max) {
    p.capacity_violations = capacity_violations(run.t, run.y, options.y_min, options.y_max);
  }
  return p;
}

ProductionReport planned_production(const YieldReference& reference, double planning_dilution,
                                    const ProductionOptions& options, double horizon,
                                    int intervals) {
  intervals += intervals % 2;
  const double h = horizon / intervals;
  ProductionReport p;
  double revenue = 0, misfit = 0;
  std::vector<double> t, y;
  for (int i = 0; i <= intervals; ++i) {
    const double ti = i * h, yi = reference.value(ti);
    const double rate = (planning_dilution - reference.log_derivative(ti)) * yi;
    const double weight = (i == 0 || i == intervals ? 1.0 : (i % 2 ? 4.0 : 2.0)) * h / 3;
    p.harvest += weight * rate;
    if (options.weight) revenue += weight * (*options.weight)(ti)*rate;
    if (options.demand) misfit += weight * std::pow(rate - (*options.demand)(ti), 2);
    t.push_back(ti);
    y.push_back(yi);
  }
  if (options.weight) p.revenue = revenue;
  if (options.demand) p.demand_misfit = misfit;
  if (options.y_min || options.y_max) {
    p.capacity_violations = capacity_violations(t, y, options.y_min, options.y_max);
  }
  return p;
}

}  // namespace yieldtrack
