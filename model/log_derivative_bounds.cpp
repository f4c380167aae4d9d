// bound_log_derivative(): interval branch and bound on y_ref'/y_ref
// (model/log_derivative_bounds.h).
#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <string>
#include <vector>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/log_derivative_bounds.h>

namespace yieldtrack {
namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

struct RatioCell {
  double from, to;
  bool smooth;
  double upper;  // sign * q <= upper on the cell
  bool operator<(const RatioCell& other) const { return upper < other.upper; }
};

// The initial cells: [from, to] cut at the switches, each switch interval a
// cell of its own (not smooth).
std::vector<RatioCell> initial_cells(const LogDerivativeSwitches& s, double from, double to) {
  std::vector<double> edges{from, to};
  for (const auto& [lo, hi] : s.intervals) edges.insert(edges.end(), {lo, hi});
  edges.insert(edges.end(), s.points.begin(), s.points.end());
  std::erase_if(edges, [&](double e) { return !(e >= from && e <= to); });
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<RatioCell> cells;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const double middle = 0.5 * (edges[i] + edges[i + 1]);
    const bool at_switch = std::any_of(s.intervals.begin(), s.intervals.end(), [&](const auto& b) {
      return b.first <= middle && middle <= b.second;
    });
    cells.push_back({edges[i], edges[i + 1], s.complete && !at_switch, 0});
  }
  if (cells.empty()) cells.push_back({from, to, false, 0});
  return cells;
}

// The search for sup (sign 1) or -inf (sign -1) of sign * q.
class RatioSearch {
 public:
  RatioSearch(const LogDerivativeEnclosure& q, double sign, const LogDerivativeBoundOptions& o)
      : q_(q), sign_(sign), options_(o) {}

  void add(double from, double to, bool smooth) {
    const std::optional<Interval> e = q_.on(from, to, smooth);
    ++boxes_;
    const double upper = !e ? kUnbounded : sign_ > 0 ? e->hi : -e->lo;
    cells_.push({from, to, smooth, upper});
    sample(0.5 * (from + to));
  }

  void sample(double t) {
    const std::optional<Interval> p = q_.at(t);
    if (!p) return;
    const double lower = sign_ > 0 ? p->lo : -p->hi;
    if (lower > best_) best_ = lower, best_at_ = t;
  }

  void refine() {
    while (!cells_.empty() && boxes_ < options_.max_boxes) {
      const RatioCell top = cells_.top();
      if (closed(top.upper)) break;
      const double middle = 0.5 * (top.from + top.to);
      if (!(middle > top.from && middle < top.to)) break;  // no room left to halve
      cells_.pop();
      add(top.from, middle, top.smooth);
      add(middle, top.to, top.smooth);
    }
  }

  // The bracket of sup (sign 1) or inf (sign -1).
  Bracket bracket() const {
    const double upper = cells_.empty() ? best_ : std::max(cells_.top().upper, best_);
    if (sign_ > 0) return {best_, upper, best_at_};
    return {-upper, -best_, best_at_};
  }
  bool closed() const { return closed(cells_.empty() ? best_ : cells_.top().upper); }
  int boxes() const { return boxes_; }

 private:
  bool closed(double upper) const {
    return upper - best_ <= options_.absolute + options_.relative * std::abs(best_);
  }

  const LogDerivativeEnclosure& q_;
  double sign_;
  const LogDerivativeBoundOptions& options_;
  std::priority_queue<RatioCell> cells_;
  double best_ = -kUnbounded, best_at_ = 0;
  int boxes_ = 0;
};

}  // namespace

LogDerivativeBounds bound_log_derivative(const LogDerivativeEnclosure& q, double from, double to,
                                         const LogDerivativeBoundOptions& options) {
  if (!(from <= to) || !std::isfinite(from) || !std::isfinite(to) || options.max_boxes < 1)
    throw std::invalid_argument("bound_log_derivative: needs finite from <= to (got [" +
                                format_number(from) + ", " + format_number(to) +
                                "]) and max_boxes >= 1 (got " + std::to_string(options.max_boxes) +
                                ")");
  const std::vector<RatioCell> cells = initial_cells(q.switches(from, to), from, to);
  LogDerivativeBounds bounds;
  bounds.closed = true;
  for (const double sign : {1.0, -1.0}) {
    RatioSearch search(q, sign, options);
    for (const RatioCell& c : cells) search.sample(c.from), search.add(c.from, c.to, c.smooth);
    search.sample(to);
    search.refine();
    (sign > 0 ? bounds.sup : bounds.inf) = search.bracket();
    bounds.closed = bounds.closed && search.closed();
    bounds.boxes += search.boxes();
  }
  bounds.enclosed = std::isfinite(bounds.sup.hi) && std::isfinite(bounds.inf.lo);
  return bounds;
}

}  // namespace yieldtrack
