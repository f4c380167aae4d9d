#include <algorithm>
#include <cmath>
#include <utility>

#include <yieldtrack/tracker/decay_fit.h>

namespace yieldtrack {
namespace {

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

// The numerical noise of |e| at the end of the run, from its last tenth. Rounding
// noise is rough from sample to sample (the largest second difference bounds it);
// an adaptive solver's dense output makes its noise smooth between steps, so a
// run that has reached its floor also has its largest |e| there. The larger of
// the two is taken: a run still decaying at its end then loses its last tenth
// (and a little more) from the fit, never fits its floor.
double noise_level(const std::vector<double>& e) {
  double rough = 0, largest = 0;
  std::size_t n = e.size(), from = n - std::max<std::size_t>(3, n / 10);
  for (std::size_t i = std::max<std::size_t>(from, 1); i + 1 < n; ++i) {
    rough = std::max(rough, std::abs(e[i - 1] - 2 * e[i] + e[i + 1]));
  }
  for (std::size_t i = from; i < n; ++i) largest = std::max(largest, std::abs(e[i]));
  return std::max(rough, largest);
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

}  // namespace

DecayFit fit_decay(const std::vector<double>& t, const std::vector<double>& v, double fit_from,
                   const DecayFitOptions& o) {
  DecayFit fit;
  if (t.size() < 5 || v.size() != t.size()) return fit;
  double floor = std::max(o.noise_floor, o.noise_factor * noise_level(v));
  std::vector<double> envelope = envelope_of(v);
  std::size_t last = t.size();
  for (std::size_t i = t.size(); i-- > 0;) {
    if (envelope[i] > floor) {
      last = i;
      break;
    }
  }
  if (last == t.size()) return fit;  // never above the noise floor
  std::size_t free = std::lower_bound(t.begin(), t.end(), fit_from) - t.begin();
  if (free >= last) return fit;
  double t_a = t[free] + (1.0 - o.tail_fraction) * (t[last] - t[free]);
  std::size_t first = std::lower_bound(t.begin(), t.end(), t_a) - t.begin();
  std::vector<double> l(t.size());
  std::vector<std::size_t> above;
  for (std::size_t i = 0; i < t.size(); ++i) {
    double magnitude = std::abs(v[i]);
    l[i] = magnitude > 0 ? std::log(magnitude) : -HUGE_VAL;
    if (i >= first && i <= last && magnitude > floor) above.push_back(i);
  }
  std::vector<std::size_t> hull = upper_hull(t, l, above);
  fit.points = static_cast<int>(hull.size());
  fit.start = t[first];
  fit.end = t[last];
  bool signal = std::log10(envelope[first] / envelope[last]) >= o.min_decades;
  if (!signal || static_cast<int>(above.size()) < o.min_fit_points) return fit;
  auto slope = envelope_slope(t, l, hull);
  if (slope) fit.rate = -*slope;
  return fit;
}

}  // namespace yieldtrack
