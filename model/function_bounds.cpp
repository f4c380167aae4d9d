// bound_minimum(): branch and bound on enclosures (see function_bounds.h).
#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <string>
#include <vector>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/function_bounds.h>

namespace yieldtrack {

namespace {

// Keeps the least value, or the first that is not finite (reported as such).
void keep_least(MinimumBound& bound, double a, double v) {
  if (!bound.finite) return;
  if (!std::isfinite(v)) bound.finite = false;
  if (!bound.finite || v < bound.value) bound.value = v, bound.where = a;
}

struct Cell {
  double from, to, lower;
  bool operator>(const Cell& other) const { return lower > other.lower; }
};

class BranchAndBound {
 public:
  BranchAndBound(const AgeFunction& f, const MinimumOptions& options) : f_(f), options_(options) {}

  // Adds [from, to] as a cell; false when f has no enclosure there.
  bool add(double from, double to) {
    const std::optional<Interval> e = f_.enclose(from, to);
    if (!e) return false;
    ++bound_.cells;
    const double lower = e->defined && !std::isnan(e->lo) ? e->lo : -kInfinity;
    cells_.push(Cell{from, to, lower});
    sample(0.5 * (from + to));
    return true;
  }

  void sample(double a) { keep_least(bound_, a, f_(a)); }

  // Halves the lowest cell until the bracket closes, the sign is decided
  // and the budget allows; false when an enclosure is missing.
  bool refine() {
    while (!cells_.empty() && bound_.finite && bound_.cells < options_.max_cells) {
      const Cell lowest = cells_.top();
      if (closed(lowest.lower) && decided(lowest.lower)) break;
      const double middle = 0.5 * (lowest.from + lowest.to);
      if (!(middle > lowest.from && middle < lowest.to)) break;  // no room left to halve
      cells_.pop();
      if (!add(lowest.from, middle) || !add(middle, lowest.to)) return false;
    }
    return true;
  }

  MinimumBound result() {
    bound_.proven = true;
    bound_.lower = cells_.empty() || !bound_.finite ? bound_.value
                                                    : std::min(cells_.top().lower, bound_.value);
    bound_.closed = closed(bound_.lower);
    return bound_;
  }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  bool closed(double lower) const {
    return bound_.value - lower <= options_.absolute + options_.relative * std::abs(bound_.value);
  }
  // Whether f >= 0 and f > 0 are both known true or false.
  bool decided(double lower) const {
    return !((lower < 0 && bound_.value >= 0) || (lower == 0 && bound_.value > 0));
  }

  const AgeFunction& f_;
  const MinimumOptions& options_;
  MinimumBound bound_;
  std::priority_queue<Cell, std::vector<Cell>, std::greater<>> cells_;
};

// The sampled check of a function without enclosure.
MinimumBound sampled_minimum(const AgeFunction& f, double from, double to, int samples) {
  std::vector<double> points = f.breakpoints(from, to);
  for (int i = 0; i < samples; ++i)
    points.push_back(from + (to - from) * i / std::max(1, samples - 1));
  std::erase_if(points, [&](double a) { return a < from || a > to; });
  const std::vector<double> values = f.evaluate(points);
  MinimumBound bound;
  for (std::size_t i = 0; i < points.size(); ++i) keep_least(bound, points[i], values[i]);
  bound.lower = bound.value;
  return bound;
}

}  // namespace

MinimumBound bound_minimum(const AgeFunction& f, double from, double to,
                           const MinimumOptions& options) {
  if (!(from <= to) || !std::isfinite(from) || !std::isfinite(to) || options.max_cells < 1 ||
      options.samples < 1)
    throw std::invalid_argument("bound_minimum: needs finite from <= to (got [" +
                                format_number(from) + ", " + format_number(to) +
                                "]), max_cells >= 1 (got " + std::to_string(options.max_cells) +
                                ") and samples >= 1 (got " + std::to_string(options.samples) + ")");
  BranchAndBound search(f, options);
  std::vector<double> edges{from};
  for (double b : f.breakpoints(from, to)) edges.push_back(b);
  edges.push_back(to);
  std::sort(edges.begin(), edges.end());
  bool enclosed = true;
  for (double a : edges) search.sample(a);
  for (std::size_t i = 0; enclosed && i + 1 < edges.size(); ++i)
    enclosed = edges[i + 1] == edges[i] || search.add(edges[i], edges[i + 1]);
  if (enclosed && search.refine()) return search.result();
  return sampled_minimum(f, from, to, options.samples);
}

}  // namespace yieldtrack
