// LogDerivativeEnclosure: naive and mean value enclosures of g / y
// (model/log_derivative_enclosure.h).
#include <algorithm>
#include <cmath>

#include <yieldtrack/model/log_derivative_enclosure.h>

namespace yieldtrack {
namespace {

// The enclosure, when it proves the function finite on the cell.
std::optional<Interval> bounded(const std::optional<Interval>& x) {
  if (!x || !x->bounded()) return std::nullopt;
  return x;
}

// g / y, proven only where y > 0 on the whole cell.
std::optional<Interval> quotient(const Interval& g, const Interval& y) {
  if (!(y.lo > 0)) return std::nullopt;
  return bounded(g / y);
}

void add_switches(const AgeFunction& f, double from, double to, LogDerivativeSwitches& s) {
  if (const Expression* tree = f.tree()) {
    const BreakpointSearch search = tree->breakpoints(from, to);
    s.complete = s.complete && search.complete;
    for (const Breakpoint& b : search.points) s.intervals.emplace_back(b.lo, b.hi);
    return;
  }
  for (double b : f.breakpoints(from, to)) s.points.push_back(b);
  s.complete = false;  // a callable's smoothness between its breakpoints is unknown
}

}  // namespace

LogDerivativeEnclosure::LogDerivativeEnclosure(AgeFunction value, AgeFunction derivative)
    : value_(std::move(value)), derivative_(std::move(derivative)) {
  if (value_.tree() && derivative_.tree()) {
    value_slope_ = value_.derivative();
    derivative_slope_ = derivative_.derivative();
  }
}

std::optional<LogDerivativeEnclosure> LogDerivativeEnclosure::of(const AgeFunction& value,
                                                                 const AgeFunction& derivative) {
  if (!value.enclose(0, 0) || !derivative.enclose(0, 0)) return std::nullopt;
  return LogDerivativeEnclosure(value, derivative);
}

std::optional<Interval> LogDerivativeEnclosure::at(double t) const {
  const std::optional<Interval> y = bounded(value_.enclose(t, t));
  const std::optional<Interval> g = bounded(derivative_.enclose(t, t));
  if (!y || !g) return std::nullopt;
  return quotient(*g, *y);
}

std::optional<Interval> LogDerivativeEnclosure::mean_value_form(double from, double to,
                                                                const Interval& y,
                                                                const Interval& g) const {
  const double middle = 0.5 * (from + to);
  const std::optional<Interval> centre = at(middle);
  const std::optional<Interval> dy = bounded(value_slope_->enclose(from, to));
  const std::optional<Interval> dg = bounded(derivative_slope_->enclose(from, to));
  if (!centre || !dy || !dg) return std::nullopt;
  const std::optional<Interval> slope = quotient(*dg * y - g * *dy, y * y);
  if (!slope) return std::nullopt;
  return bounded(*centre + *slope * (Interval{from, to} - Interval::point(middle)));
}

std::optional<Interval> LogDerivativeEnclosure::on(double from, double to, bool smooth) const {
  const std::optional<Interval> y = bounded(value_.enclose(from, to));
  const std::optional<Interval> g = bounded(derivative_.enclose(from, to));
  if (!y || !g) return std::nullopt;
  const std::optional<Interval> naive = quotient(*g, *y);
  if (!naive || !smooth || !has_mean_value_form() || !(from < to)) return naive;
  const std::optional<Interval> form = mean_value_form(from, to, *y, *g);
  if (!form) return naive;
  // Both contain q on the cell, so they meet; rounding cannot make them disjoint.
  return Interval{std::max(naive->lo, form->lo), std::min(naive->hi, form->hi)};
}

LogDerivativeSwitches LogDerivativeEnclosure::switches(double from, double to) const {
  LogDerivativeSwitches s;
  add_switches(value_, from, to, s);
  add_switches(derivative_, from, to, s);
  std::sort(s.intervals.begin(), s.intervals.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& [lo, hi] : s.intervals) {
    if (!merged.empty() && lo <= merged.back().second) {
      merged.back().second = std::max(merged.back().second, hi);
    } else {
      merged.emplace_back(lo, hi);
    }
  }
  s.intervals = std::move(merged);
  std::sort(s.points.begin(), s.points.end());
  return s;
}

}  // namespace yieldtrack
