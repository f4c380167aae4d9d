// Expression::breakpoints: interval bisection of [lo, hi] on the switching
// of the non-smooth nodes. On a cell X every node is enclosed; a node is
// decided on X when its selector cannot change there (abs, sign: the argument
// keeps its sign; rint: floor(u + 0.5) is one integer; min, max: one argument
// stays below the other; a comparison, && or || has one value; ?: a condition
// surely true or surely false). A cell where every node is decided holds no
// breakpoint (f is smooth there, where defined); an undecided cell is halved
// until it is `tolerance` wide, and adjacent such cells form one breakpoint.
//
// A breakpoint [l, r] is a jump when f is proven discontinuous there: with
// e = 1e-6 max(1, |l|) and M >= |f'| on [l - e, r + e] (the enclosure of the
// a.e. derivative tree), a continuous f with that derivative would change by
// at most M (r - l + 2 e) between l - e and r + e; a larger gap between the
// enclosures of f at those two points is a jump. Else it is a kink.
#include <algorithm>
#include <cmath>
#include <vector>

#include "expr/expression_data.h"
#include <yieldtrack/expr/expression.h>

namespace yieldtrack {

namespace {

bool has_sign(const Interval& u) { return u.lo > 0 || u.hi < 0; }

bool node_decided(Operation op, const Interval& self, const Interval& a, const Interval& b) {
  if (!a.defined || !b.defined) return false;
  switch (op) {
    case Operation::kAbs:
      return has_sign(a) || (a.lo == 0 && a.hi == 0);
    case Operation::kSign:
    case Operation::kRint:
      return self.defined && self.is_point();
    case Operation::kMin:
    case Operation::kMax:
      return a.hi < b.lo || b.hi < a.lo;
    case Operation::kIf:
      return a.defined && (!a.contains(0.0) || (a.lo == 0 && a.hi == 0));
    default:  // comparisons, && and ||
      return self.defined && self.is_point();
  }
}

struct Cell {
  double lo, hi;
};

}  // namespace

BreakpointSearch Expression::breakpoints(double lo, double hi,
                                         const BreakpointOptions& options) const {
  BreakpointSearch search;
  const std::vector<int> nonsmooth = nonsmooth_nodes();
  if (nonsmooth.empty() || !(lo < hi)) return search;
  const std::span<const ExpressionNode> nodes = this->nodes();
  std::vector<Cell> pending{{lo, hi}}, undecided;
  int evaluations = 0;
  while (!pending.empty()) {
    const Cell cell = pending.back();
    pending.pop_back();
    if (++evaluations > options.budget) {
      search.complete = false;
      break;
    }
    const std::vector<Interval> v = enclose_nodes({cell.lo, cell.hi});
    const bool all_decided = std::all_of(nonsmooth.begin(), nonsmooth.end(), [&](int i) {
      const ExpressionNode& n = nodes[i];
      const Interval& a = v[n.arg[0]];
      return node_decided(n.op, v[i], a, n.arg[1] >= 0 ? v[n.arg[1]] : a);
    });
    if (all_decided) continue;
    const double width = options.tolerance * std::max({1.0, std::abs(cell.lo), std::abs(cell.hi)});
    const double middle = 0.5 * (cell.lo + cell.hi);
    if (cell.hi - cell.lo <= width || !(cell.lo < middle && middle < cell.hi)) {
      undecided.push_back(cell);
      continue;
    }
    pending.push_back({cell.lo, middle});  // the left half next: cells come out ascending
    pending.push_back({middle, cell.hi});
    std::swap(pending[pending.size() - 1], pending[pending.size() - 2]);
  }
  std::sort(undecided.begin(), undecided.end(),
            [](const Cell& a, const Cell& b) { return a.lo < b.lo; });
  std::vector<Cell> merged;
  for (const Cell& c : undecided) {
    if (!merged.empty() && c.lo <= merged.back().hi)
      merged.back().hi = std::max(merged.back().hi, c.hi);
    else
      merged.push_back(c);
  }
  const Expression slope = derivative(variable());
  for (const Cell& c : merged) {
    if (c.lo <= lo || c.hi >= hi) continue;  // a switch at an end of [lo, hi]
    Breakpoint b{0.5 * (c.lo + c.hi), c.lo, c.hi, false};
    const double e = 1e-6 * std::max(1.0, std::abs(c.lo));
    const double left = c.lo - e, right = c.hi + e;
    const Interval fl = enclose(Interval::point(left)), fr = enclose(Interval::point(right));
    const Interval m = abs(slope.enclose({left, right}));
    if (fl.bounded() && fr.bounded() && m.bounded()) {
      const Interval change = m * (Interval::point(right) - Interval::point(left));
      const Interval gap = fr - fl;
      b.jump = gap.lo > change.hi || -gap.hi > change.hi;
    }
    search.points.push_back(b);
  }
  return search;
}

}  // namespace yieldtrack
